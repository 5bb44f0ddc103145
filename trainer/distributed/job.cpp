#include "distributed/job.hpp"

#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <list>
#include <stdexcept>

#include "rcss/interrupt.hpp"

#ifdef FS_HAVE_MPI
#include <mpi.h>
#endif

namespace distributed {
namespace {

Job* g_job = nullptr;

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown host";
  return name;
}

#ifdef FS_HAVE_MPI
// Started by mpirun (Open MPI) or by srun (PMIx / PMI)?
bool under_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

struct Pending {
  MPI_Request request;
  std::vector<std::uint8_t> bytes;
};
std::list<Pending> g_pending;  // a list: requests must not move while MPI holds them

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string("MPI: ") + what + ": " +
                           std::string(text, static_cast<std::size_t>(length)));
}
#endif

}  // namespace

bool built_with_mpi() {
#ifdef FS_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Job::Job(int& argc, char**& argv) {
  ranks_.push_back({host_name(), static_cast<long>(::getpid())});
  g_job = this;
#ifdef FS_HAVE_MPI
  if (!under_launcher()) return;
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI: MPI_Init_thread failed");
  mpi_ = true;
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("MPI: the library gives no thread support");
  int size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // Every rank's host and pid, for messages that name a rank.
  char mine[256] = {};
  const std::string h = ranks_[0].host.substr(0, sizeof mine - 1);
  h.copy(mine, h.size());
  std::vector<char> hosts(static_cast<std::size_t>(size) * sizeof mine);
  std::vector<long> pids(static_cast<std::size_t>(size));
  long pid = ranks_[0].pid;
  check(MPI_Allgather(mine, sizeof mine, MPI_CHAR, hosts.data(), sizeof mine, MPI_CHAR, MPI_COMM_WORLD),
        "gathering the ranks' hosts");
  check(MPI_Allgather(&pid, 1, MPI_LONG, pids.data(), 1, MPI_LONG, MPI_COMM_WORLD),
        "gathering the ranks' pids");
  ranks_.clear();
  for (int r = 0; r < size; ++r)
    ranks_.push_back({std::string(hosts.data() + static_cast<std::size_t>(r) * sizeof mine),
                      pids[static_cast<std::size_t>(r)]});
#else
  (void)argc;
  (void)argv;
  // Several copies of a trainer without MPI would each run the whole command.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v); n && std::atoi(n) > 1)
      throw std::runtime_error("started as one of " + std::string(n) +
                               " MPI ranks, but this trainer was built without MPI: install Open MPI "
                               "(tools/setup) and build again");
#endif
}

Job::~Job() {
#ifdef FS_HAVE_MPI
  // Stopped by a signal, mpirun is ending the job (a rank may be gone): no goodbyes.
  if (mpi_ && !rcss::stop_requested()) {
    if (rank_ == 0)
      for (int r = 1; r < size(); ++r) post(r, Tag::Stop, {});
    while (!sends_done()) ::usleep(100);
    MPI_Finalize();
  }
#endif
  g_job = nullptr;
}

std::string Job::describe(int rank) const {
  const Rank& r = ranks_.at(static_cast<std::size_t>(rank));
  return "rank " + std::to_string(rank) + " (host " + r.host + ", pid " + std::to_string(r.pid) + ")";
}

void Job::abort(int code) {
#ifdef FS_HAVE_MPI
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

Job* Job::current() { return g_job; }

int job_size() { return g_job ? g_job->size() : 1; }

#ifdef FS_HAVE_MPI
void post(int destination, Tag tag, std::vector<std::uint8_t> bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw std::length_error("MPI: message too long");
  Pending& p = g_pending.emplace_back();
  p.bytes = std::move(bytes);
  check(MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, destination,
                  static_cast<int>(tag), MPI_COMM_WORLD, &p.request),
        "sending");
}

bool sends_done() {
  for (auto it = g_pending.begin(); it != g_pending.end();) {
    int done = 0;
    check(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "completing a send");
    it = done ? g_pending.erase(it) : std::next(it);
  }
  return g_pending.empty();
}

bool receive(int source, Message& out) {
  int waiting = 0;
  MPI_Status status;
  check(MPI_Iprobe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status),
        "probing");
  if (!waiting) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  out.source = status.MPI_SOURCE;
  out.tag = static_cast<Tag>(status.MPI_TAG);
  out.bytes.resize(static_cast<std::size_t>(count));
  check(MPI_Recv(out.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "receiving");
  return true;
}
#else
void post(int, Tag, std::vector<std::uint8_t>) { throw std::logic_error("built without MPI"); }
bool sends_done() { return true; }
bool receive(int, Message&) { return false; }
#endif

}  // namespace distributed
