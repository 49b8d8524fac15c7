// tests/consumer/project/mpi_samples.cpp
// A research code's samples over MPI ranks with the installed jampack::mpi (built where jampack
// was built with JAMPACK_MPI): 6 samples of a chaotic map, gathered to rank 0 through a
// checkpoint's exact text, equal run_samples' bit for bit. install_and_consume runs it as one
// rank (MPI without a launcher); the two-rank checks are tests/protocol/mpi_samples.mpi.cpp.
#include <jampack/io/checkpoint.hpp>
#include <jampack/protocol/mpi_samples.hpp>

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  const boost::mpi::environment env(argc, argv, boost::mpi::threading::funneled);
  const boost::mpi::communicator world;
  auto fn = [](int k) {
    double x = 0.3 + 0.05 * k;
    for (int i = 0; i < 1000; ++i) x = 3.99 * x * (1 - x);
    return x;
  };
  auto encode = [](double v) {
    jampack::checkpoint cp;
    cp.put_value("v", v);
    return cp.text();
  };
  auto decode = [](const std::string& text) { return jampack::checkpoint::parse(text, "(wire)").get<double>("v"); };
  const auto out = jampack::run_samples_mpi(world, 6, 2, fn, encode, decode);
  if (world.rank() != 0) return 0;
  const auto threaded = jampack::run_samples(6, 1, fn);
  for (std::size_t k = 0; k < out.size(); ++k)
    if (out.size() != 6 || !out[k].ok() || std::memcmp(&out[k].value, &threaded[k].value, sizeof(double)) != 0) {
      std::fprintf(stderr, "sample %zu differs from run_samples\n", k);
      return 1;
    }
  std::printf("mpi samples: %zu over %d rank(s), the same bits as run_samples\n", out.size(), world.size());
  return 0;
}
