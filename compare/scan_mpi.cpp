#include "compare/scan_mpi.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "compare/levels.hpp"
#include "core/scene/errors.hpp"

#ifdef VGAS_HAVE_MPI
// The C API only: Open MPI's deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "core/io/result_image.hpp"
#endif

namespace vgas::compare {
namespace {
MpiWorld world_state;
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}
}  // namespace

const MpiWorld& mpi_world() { return world_state; }

#ifndef VGAS_HAVE_MPI

bool mpi_built() { return false; }
std::string mpi_description() { return "no"; }
MpiSession::MpiSession() {
  if (launched_by_mpi() && std::getenv("OMPI_COMM_WORLD_SIZE") && std::string(std::getenv("OMPI_COMM_WORLD_SIZE")) != "1") {
    // Every copy would run the whole scan and fight over its file: refuse instead.
    std::fprintf(stderr, "vgas: error: started by mpirun, but this vgas was built without MPI (see `vgas --version`); "
                         "allowed: rebuild with Open MPI (libopenmpi-dev) or run without mpirun (threads only)\n");
    std::exit(2);
  }
}
MpiSession::~MpiSession() = default;
void mpi_abort(int code) { std::exit(code); }
ScanSummary execute_tasks_mpi(const std::vector<ScanTask>&, const SolverLookup&, int, Progress&,
                              const std::function<bool()>&) {
  throw RuntimeFailure("execute_tasks_mpi: this vgas was built without MPI");
}
int serve_scan_tasks(const std::vector<ScanTask>&, const SolverLookup&, int, const std::function<bool()>&) {
  throw RuntimeFailure("serve_scan_tasks: this vgas was built without MPI");
}

#else

bool mpi_built() { return true; }
std::string mpi_description() {
#ifdef OMPI_MAJOR_VERSION
  const std::string library = fmt::format("Open MPI {}.{}.{}", OMPI_MAJOR_VERSION, OMPI_MINOR_VERSION, OMPI_RELEASE_VERSION);
#else
  const std::string library = "MPI";
#endif
  return fmt::format("yes ({}, MPI {}.{})", library, MPI_VERSION, MPI_SUBVERSION);
}

MpiSession::MpiSession() {
  if (!launched_by_mpi()) return;
  int provided = 0;
  // Only the main thread of a rank calls MPI; the threads that run points never do.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &world_state.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_state.size);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &world_state.local_size);
  MPI_Comm_free(&local);
}

MpiSession::~MpiSession() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (initialised && !finalised) MPI_Finalize();
}

void mpi_abort(int code) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

namespace {

enum Tag : int {
  request_chain = 1,  // worker -> 0: one of my threads is free
  chain = 2,          // 0 -> worker: task indices, run them in order
  no_more = 3,        // 0 -> worker: nothing left for that thread
  point_result = 4,   // worker -> 0: task index, then the Result as an HDF5 image
  point_failure = 5,  // worker -> 0: task index, then why
  finished = 6,       // worker -> 0: all my threads have stopped
};

// Blocking receives spin in Open MPI and would take a core from the points: every rank polls with
// MPI_Iprobe and sleeps a little while nothing arrives.
constexpr auto poll_interval = std::chrono::milliseconds(2);

struct Message {
  int source = 0, tag = 0;
  std::string bytes;
};

std::optional<Message> try_receive() {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
  MPI_Recv(m.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
}

void send(int dest, int tag, const std::string& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

std::string with_index(std::uint64_t task, const std::string& payload) {
  std::string s(sizeof task, '\0');
  std::memcpy(s.data(), &task, sizeof task);
  return s + payload;
}
std::uint64_t index_of(const std::string& bytes) {
  std::uint64_t task = 0;
  if (bytes.size() < sizeof task) throw RuntimeFailure("MPI scan: a message from a rank is truncated");
  std::memcpy(&task, bytes.data(), sizeof task);
  return task;
}

// Every rank must hold the same list of tasks (same command line, same scene files): rank 0 hands
// out indices into it. FNV-1a over each task's base scene, overrides and point key.
void check_same_tasks(const std::vector<ScanTask>& tasks) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
    h = (h ^ 0xff) * 1099511628211ULL;
  };
  mix(std::to_string(tasks.size()));
  for (const ScanTask& t : tasks) {
    mix(t.base->source_text);
    for (auto& o : t.base->overrides) mix(o);
    mix(t.point.key());
  }
  std::uint64_t lo = 0, hi = 0;
  MPI_Allreduce(&h, &lo, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(&h, &hi, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  if (lo != hi)
    throw InputError("mpirun", "scan", "the ranks see different scans (different command lines or scene files on "
                                       "different machines); allowed: the same command and the same scene files on every rank");
}

// What the threads of one rank hand to its main thread, in the order it happened.
struct Outcome {
  enum Kind { result, failure, chain_done } kind;
  std::size_t task = 0;
  std::optional<Result> r;
  std::string why;
};

class OutcomeQueue {
 public:
  void push(Outcome o) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(o));
  }
  std::deque<Outcome> take() {
    std::lock_guard lock(mutex_);
    std::deque<Outcome> out;
    out.swap(queue_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::deque<Outcome> queue_;
};

// Runs one chain on its own thread, reporting into `queue` and ending with chain_done.
std::thread start_chain(const std::vector<ScanTask>& tasks, std::vector<std::size_t> indices, const SolverLookup& lookup,
                        const std::function<bool()>& cancelled, OutcomeQueue& queue) {
  return std::thread([&tasks, indices = std::move(indices), &lookup, cancelled, &queue] {
    run_chain(
        tasks, indices, lookup, cancelled,
        [&](std::size_t i, Result r) { queue.push({Outcome::result, i, std::move(r), {}}); },
        [&](std::size_t i, const std::string& why) { queue.push({Outcome::failure, i, std::nullopt, why}); });
    queue.push({Outcome::chain_done, 0, std::nullopt, {}});
  });
}

std::string encode_chain(const std::vector<std::size_t>& indices) {
  std::vector<std::uint64_t> v(indices.begin(), indices.end());
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(std::uint64_t));
}
std::vector<std::size_t> decode_chain(const std::string& bytes) {
  std::vector<std::uint64_t> v(bytes.size() / sizeof(std::uint64_t));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(std::uint64_t));
  return {v.begin(), v.end()};
}

// Rank 0's book of outcomes: stores a result (the one writer: rank 0's main thread), or counts a
// failure, and moves the progress on.
struct OutcomeRecorder {
  const std::vector<ScanTask>& tasks;
  ScanSummary& summary;
  Progress& progress;

  void operator()(Outcome& o) {
    const ScanTask& t = tasks.at(o.task);
    if (o.kind == Outcome::result) {
      try {
        const bool complete = o.r->complete;
        t.store->add(t.point.key(), std::move(*o.r));  // the one writer: rank 0's main thread
        ++summary.ran;
        if (!complete) ++summary.incomplete;
      } catch (const std::exception& e) {  // as a threaded scan: the point counts as failed
        o.why = e.what();
        o.kind = Outcome::failure;
      }
    }
    if (o.kind == Outcome::failure) {
      ++summary.failed;
      summary.failures.push_back(t.point.key() + ": " + o.why);
      progress.message(fmt::format("point {} failed: {}", t.point.key(), o.why));
    }
    progress.add(1);
  }
};

// One message from a worker rank: a request for a chain, a point's result or failure, or its end.
void handle_worker_message(const Message& m, const std::function<std::optional<std::vector<std::size_t>>()>& take_chain,
                           OutcomeRecorder& record, int& workers_finished) {
  switch (m.tag) {
    case request_chain:
      if (auto c = take_chain()) send(m.source, chain, encode_chain(*c));
      else send(m.source, no_more, {});
      break;
    case point_result: {
      Outcome o{Outcome::result, index_of(m.bytes), std::nullopt, {}};
      try {
        o.r = result_from_image(m.bytes.substr(sizeof(std::uint64_t)), scene_sections());
      } catch (const std::exception& e) {  // a point that cannot be read back counts as failed
        o.kind = Outcome::failure;
        o.why = fmt::format("its result from rank {} could not be read: {}", m.source, e.what());
      }
      record(o);
      break;
    }
    case point_failure: {
      Outcome o{Outcome::failure, index_of(m.bytes), std::nullopt, m.bytes.substr(sizeof(std::uint64_t))};
      record(o);
      break;
    }
    case finished: ++workers_finished; break;
    default:  // a protocol error: end the job (throwing here would leave the threads running)
      std::fprintf(stderr, "vgas: failed: MPI scan: unexpected message tag %d from rank %d\n", m.tag, m.source);
      mpi_abort(1);
  }
}

}  // namespace

ScanSummary execute_tasks_mpi(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                              Progress& progress, const std::function<bool()>& cancelled) {
  check_same_tasks(tasks);
  ScanSummary summary;
  summary.requested = static_cast<int>(tasks.size());
  const auto chains = plan_chains(tasks, summary.skipped);
  progress.set_total(summary.requested - summary.skipped, "points");
  progress.message(fmt::format("{} MPI ranks{}", world_state.size,
                               summary.skipped ? fmt::format("; {} of {} points already stored", summary.skipped, summary.requested) : ""));

  std::size_t next = 0;  // the next chain to hand out; only the main thread touches it
  auto stop = [&] { return cancelled && cancelled(); };
  const std::function<std::optional<std::vector<std::size_t>>()> take_chain =
      [&]() -> std::optional<std::vector<std::size_t>> {
    if (stop() || next >= chains.size()) return std::nullopt;
    return chains[next++];
  };

  OutcomeRecorder record{tasks, summary, progress};

  // Rank 0's own threads take chains from the same plan, through its main thread.
  OutcomeQueue local;
  std::vector<std::thread> running;
  int local_running = 0;
  for (int i = 0; i < std::max(1, threads); ++i) {
    auto c = take_chain();
    if (!c) break;
    running.push_back(start_chain(tasks, std::move(*c), lookup, cancelled, local));
    ++local_running;
  }

  int workers_finished = 0;
  const int workers = world_state.size - 1;
  // Interrupted (Ctrl-C, or SIGTERM at a batch job's time limit): the other ranks stop too and say
  // so; one that does not within a grace time (killed, or on a machine that got no signal) is not
  // waited for, its point in progress is lost and a rerun resumes.
  std::optional<std::chrono::steady_clock::time_point> give_up;
  while (workers_finished < workers || local_running > 0) {
    if (stop() && local_running == 0) {
      if (!give_up) give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      if (std::chrono::steady_clock::now() > *give_up) break;
    }
    bool busy = false;
    while (auto m = try_receive()) {
      busy = true;
      handle_worker_message(*m, take_chain, record, workers_finished);
    }
    for (Outcome& o : local.take()) {
      busy = true;
      if (o.kind != Outcome::chain_done) {
        record(o);
        continue;
      }
      --local_running;  // that thread is done; give its slot the next chain
      if (auto c = take_chain()) {
        running.push_back(start_chain(tasks, std::move(*c), lookup, cancelled, local));
        ++local_running;
      }
    }
    if (!busy) std::this_thread::sleep_for(poll_interval);
  }
  for (auto& th : running) th.join();
  progress.finish();
  return summary;
}

int serve_scan_tasks(const std::vector<ScanTask>& tasks, const SolverLookup& lookup, int threads,
                     const std::function<bool()>& cancelled) {
  check_same_tasks(tasks);
  auto stop = [&] { return cancelled && cancelled(); };
  const int slots = std::max(1, threads);
  int closed = 0;  // slots that will get no more work
  for (int i = 0; i < slots; ++i) send(0, request_chain, {});
  OutcomeQueue queue;
  std::vector<std::thread> running;
  while (closed < slots) {
    bool busy = false;
    // Results before requests: what a thread finished reaches rank 0 before that thread asks again.
    for (Outcome& o : queue.take()) {
      busy = true;
      if (o.kind == Outcome::result) {
        std::string image;
        try {
          image = result_to_image(*o.r);
        } catch (const std::exception& e) {
          send(0, point_failure, with_index(o.task, std::string("its result could not be sent: ") + e.what()));
          continue;
        }
        send(0, point_result, with_index(o.task, image));
      } else if (o.kind == Outcome::failure) send(0, point_failure, with_index(o.task, o.why));
      else if (stop()) ++closed;
      else send(0, request_chain, {});
    }
    while (auto m = try_receive()) {
      busy = true;
      if (m->tag == no_more) {
        ++closed;
      } else if (m->tag == chain) {
        if (stop()) ++closed;  // interrupted: not started, rank 0 stores nothing of it
        else running.push_back(start_chain(tasks, decode_chain(m->bytes), lookup, cancelled, queue));
      } else {
        std::fprintf(stderr, "vgas: failed: MPI scan: unexpected message tag %d from rank %d\n", m->tag, m->source);
        mpi_abort(1);
      }
    }
    if (!busy) std::this_thread::sleep_for(poll_interval);
  }
  for (auto& th : running) th.join();
  send(0, finished, {});
  return stop() ? 1 : 0;
}

#endif

}  // namespace vgas::compare
