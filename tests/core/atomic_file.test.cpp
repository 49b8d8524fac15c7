// atomic_file: a file appears whole under its final name at commit() or not at all.
// - before commit() nothing is under the final name (the text sits in <name>.jampack-partial);
//   after it the final file holds exactly what was written and no partial file is left;
// - commit() replaces an existing file whole;
// - destroyed without commit() (a failed run), it leaves neither the final nor the partial file,
//   and an existing file under the final name is untouched;
// - a directory that does not exist, or a path through a regular file, is refused at
//   construction with invalid_input naming the path; a final name that is a directory is refused
//   at commit() naming it, and the partial file is cleaned up.

#include <doctest/doctest.h>

#include <jampack/core/atomic_file.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <unistd.h>

using namespace jampack;
namespace fs = std::filesystem;

namespace {

/// A fresh directory for one test case, removed with everything in it.
struct scratch_dir {
  fs::path dir;
  explicit scratch_dir(const std::string& tag)
      : dir(fs::temp_directory_path() / ("jampack-atomic-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~scratch_dir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

long files_in(const fs::path& dir) {
  long n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("atomic_file: nothing under the final name before commit, exactly the text after, no partial file left") {
  scratch_dir d("commit");
  const std::string path = d / "table.csv";
  {
    atomic_file f(path);
    CHECK(f.path() == path);
    f.stream() << "gamma,sigma\n" << 0.1 << ',' << 1.0 / 3 << '\n';
    CHECK_FALSE(fs::exists(path));
    CHECK(fs::exists(path + ".jampack-partial"));
    f.commit();
    CHECK(fs::exists(path));
    CHECK_FALSE(fs::exists(path + ".jampack-partial"));
  }
  std::ostringstream expect;
  expect.precision(17);  // max_digits10: the stream's doubles read back to their bits
  expect << "gamma,sigma\n" << 0.1 << ',' << 1.0 / 3 << '\n';
  CHECK(contents(path) == expect.str());
  CHECK(files_in(d.dir) == 1);
}

TEST_CASE("atomic_file: commit replaces an existing file whole; without commit the old file is untouched") {
  scratch_dir d("replace");
  const std::string path = d / "out.data";
  std::ofstream(path) << "old\n";
  {
    atomic_file f(path);
    f.stream() << "new\n";
    CHECK(contents(path) == "old\n");  // readers still see the whole old file
    f.commit();
  }
  CHECK(contents(path) == "new\n");
  {
    atomic_file f(path);
    f.stream() << "half a tab";
  }  // a run that failed before commit
  CHECK(contents(path) == "new\n");
  CHECK_FALSE(fs::exists(path + ".jampack-partial"));
  CHECK(files_in(d.dir) == 1);
}

TEST_CASE("atomic_file destroyed without commit leaves no file at all") {
  scratch_dir d("abandon");
  const std::string path = d / "never.csv";
  {
    atomic_file f(path);
    f.stream() << std::string(100000, 'x');
  }
  CHECK_FALSE(fs::exists(path));
  CHECK_FALSE(fs::exists(path + ".jampack-partial"));
  CHECK(files_in(d.dir) == 0);
}

TEST_CASE("atomic_file refuses a path it cannot write with invalid_input naming the path") {
  scratch_dir d("refuse");
  const std::string missing = d / "no-such-dir/out.csv";
  CHECK_THROWS_WITH_AS(atomic_file{missing}, doctest::Contains(missing.c_str()), invalid_input);
  std::ofstream(d / "plain") << "a file, not a directory\n";
  const std::string through_file = d / "plain/out.csv";
  CHECK_THROWS_WITH_AS(atomic_file{through_file}, doctest::Contains(through_file.c_str()), invalid_input);
  // the final name is a directory (with a file in it): the rename fails at commit
  const std::string dir_target = d / "taken";
  fs::create_directories(dir_target);
  std::ofstream(dir_target + "/inside") << "x\n";
  atomic_file f(dir_target);
  f.stream() << "text\n";
  CHECK_THROWS_WITH_AS(f.commit(), doctest::Contains(dir_target.c_str()), invalid_input);
  CHECK_FALSE(fs::exists(dir_target + ".jampack-partial"));
  CHECK(fs::is_directory(dir_target));
}
