# The ten-line example of README.md is examples/01_scene_pressure/main.cpp, word for word, and
# it runs: a relaxed 3D BD packing at phi = 0.70 is jammed, so its pressure is positive.
SRC=$(cd "$(dirname "$0")/../.." && pwd)
. "$(dirname "$0")/lib.sh"
sed -n '/^```cpp$/,/^```$/p' "$SRC/README.md" | sed '1d;$d' > readme.cpp
sed -n '/^\/\/\[ scene_pressure$/,/^\/\/\]$/p' "$SRC/examples/01_scene_pressure/main.cpp" | sed '1d;$d' > example.cpp
if [ -s readme.cpp ] && diff readme.cpp example.cpp; then echo "ok: README example = examples/01"; else echo "FAIL: README example differs"; failures=$((failures + 1)); fi
"$BIN/example-scene-pressure" > out.txt || { echo "example failed"; exit 1; }
cat out.txt
check "pressure" "$(value_of pressure out.txt)" "v > 1e-4 && v < 1"
finish
