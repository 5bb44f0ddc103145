// The processes of one trainer command: this process alone, or the ranks of an Open MPI job
// (`mpirun -n N trainer ...`, or `srun` under Slurm). Rank 0 runs the command; every other rank
// serves evaluations (farm.hpp) until rank 0 ends the job. MPI is started only when a launcher
// started us, so a plain `trainer` never touches it, and a trainer built without MPI is always
// a job of one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace distributed {

struct Rank {
  std::string host;
  long pid = 0;
};

class Job {
 public:
  Job(int& argc, char**& argv);
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;
  ~Job();  // stops the workers and ends MPI (unless aborted)

  int rank() const { return rank_; }
  int size() const { return static_cast<int>(ranks_.size()); }
  const std::vector<Rank>& ranks() const { return ranks_; }
  // "rank 2 (host h, pid 123)"
  std::string describe(int rank) const;

  // Rank 0, after an error: ends every rank at once (MPI_Abort), since workers may be blocked
  // on messages that will never come.
  [[noreturn]] void abort(int code);

  // The job of this process (one exists while main runs), or nullptr.
  static Job* current();

 private:
  int rank_ = 0;
  bool mpi_ = false;
  std::vector<Rank> ranks_;
};

bool built_with_mpi();
// The ranks of this process's job: 1 alone, or without a job (as in tests).
int job_size();

// Message passing between rank 0 and the workers, on MPI_COMM_WORLD; only the thread that
// made the job calls these.
enum class Tag { Setup = 1, Ready = 2, Chunk = 3, Records = 4, Failure = 5, Stop = 6 };
struct Message {
  int source = -1;
  Tag tag = Tag::Stop;
  std::vector<std::uint8_t> bytes;
};
// Sends without waiting for delivery: the bytes are kept until the send completes.
void post(int destination, Tag tag, std::vector<std::uint8_t> bytes);
// Completes the posted sends it can; true when none is left.
bool sends_done();
// A waiting message from `source` (-1: any), if one has arrived.
bool receive(int source, Message& out);

}  // namespace distributed
