"""Reads the `key: value` summary lines every jampack program prints at its end."""


def summary(path):
    out = {}
    with open(path) as f:
        for line in f:
            if ": " in line:
                k, v = line.rstrip("\n").split(": ", 1)
                out[k] = v
    return out
