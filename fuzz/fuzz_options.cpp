// libFuzzer target: the command lines of the five programs, parsed and checked as their mains
// do before any work (examples/tools/<program>_options.hpp). Input: the program's name on the
// first line (generate, measure, shear, jam, hs), then one argument per line. Property: every
// command line is accepted, or refused by po::error (malformed or unknown option) or
// invalid_input (a bad value) with a message that names an option or the argument; never another
// exception, a crash, a hang, undefined behaviour or a leak.

#include "generate_options.hpp"
#include "hs_options.hpp"
#include "jam_options.hpp"
#include "measure_options.hpp"
#include "shear_options.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct program {
  const char* name;
  tools::po::options_description (*options)();
  void (*check)(const tools::po::variables_map&);
};
const program programs[] = {
    {"generate", tools::generate_options, tools::check_generate_options},
    {"measure", tools::measure_options, tools::check_measure_options},
    {"shear", tools::shear_options, tools::check_shear_options},
    {"jam", tools::jam_options, tools::check_jam_options},
    {"hs", tools::hs_options, tools::check_hs_options},
};

std::ostringstream& help_sink() {
  static std::ostringstream s;
  return s;
}

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "jampack fuzz: %s\n", why.c_str());
  std::abort();
}

void one(const program& p, std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  try {
    const auto desc = p.options();
    tools::po::variables_map vm;
    if (tools::parse(static_cast<int>(args.size()), argv.data(), desc, vm, "usage")) p.check(vm);
  } catch (const tools::po::error& e) {
    if (std::string(e.what()).empty()) fail(std::string(p.name) + ": po::error without a message");
  } catch (const jampack::invalid_input& e) {
    const std::string m = e.what();
    if (m.find("--") == std::string::npos && m.find("argument ") == std::string::npos)
      fail(std::string(p.name) + ": a refusal that names no option or argument: " + m);
  }
  // anything else propagates: libFuzzer reports the uncaught exception as a crash
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::cout.rdbuf(help_sink().rdbuf());  // --help text goes nowhere
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string cur;
  for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') { args.push_back(cur); cur.clear(); }
    else if (c != '\0') cur += c;
  }
  if (args.size() < 64) args.push_back(cur);
  for (const auto& p : programs)
    if (args[0] == p.name) {
      one(p, args);
      help_sink().str("");  // the help text appends: keep it from growing
      break;
    }
  return 0;
}
