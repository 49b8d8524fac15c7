#pragma once
// The MPI job a program's samples run in. Built with jampack::mpi (JAMPACK_HAS_MPI) and started
// by a launcher (mpirun, srun), the program initializes MPI (thread level funneled) and
// run_samples goes over the ranks (jampack::run_samples_mpi); otherwise, or with one rank, it
// is jampack::run_samples on threads and MPI is never initialized, so a program started
// without a launcher behaves as in a build without MPI.

#include <jampack/protocol/samples.hpp>

#include <cstdlib>
#include <optional>
#include <utility>

#ifdef JAMPACK_HAS_MPI
#include <jampack/protocol/mpi_samples.hpp>

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#endif

namespace tools {

/// True when a launcher started this process as a rank of an MPI job (Open MPI's mpirun, or a
/// PMI launcher such as MPICH's or Slurm's srun).
inline bool started_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

class mpi_job {
 public:
  mpi_job(int& argc, char**& argv) {
#ifdef JAMPACK_HAS_MPI
    if (!started_by_mpi_launcher()) return;
    m_env.emplace(argc, argv, boost::mpi::threading::funneled);
    m_world.emplace();
#else
    (void)argc, (void)argv;
#endif
  }
  int rank() const {
#ifdef JAMPACK_HAS_MPI
    if (m_world) return m_world->rank();
#endif
    return 0;
  }
  int size() const {
#ifdef JAMPACK_HAS_MPI
    if (m_world) return m_world->size();
#endif
    return 1;
  }
  /// Rank 0 alone prints and writes the run's files.
  bool root() const { return rank() == 0; }

  /// The outcomes of fn(k), k < samples, in sample order (empty on ranks other than 0):
  /// run_samples_mpi over the ranks, each value through encode/decode, when the job has more
  /// than one rank, run_samples on `threads` threads otherwise.
  template <class Fn, class Encode, class Decode, class Done>
  auto run_samples(int samples, int threads, Fn&& fn, Encode&& encode, Decode&& decode, Done&& on_done) const {
#ifdef JAMPACK_HAS_MPI
    if (size() > 1) return jampack::run_samples_mpi(*m_world, samples, threads, fn, encode, decode, on_done);
#endif
    (void)encode, (void)decode;
    return jampack::run_samples(samples, threads, std::forward<Fn>(fn), std::forward<Done>(on_done));
  }

 private:
#ifdef JAMPACK_HAS_MPI
  std::optional<boost::mpi::environment> m_env;
  std::optional<boost::mpi::communicator> m_world;
#endif
};

}  // namespace tools
