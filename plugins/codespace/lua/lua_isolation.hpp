#pragma once
// codespace/lua: runs program code in a forked child process, so that no program can stall the
// process that asked for it. The in-process limits of the Sandbox (memory cap, instruction
// budget, clock checks) stop almost every program inside the child and let it report a clear
// error; the parent's wall-clock kill (SIGKILL at the deadline) ends the rest, e.g. a program
// stuck in one library call that walks metamethod chains and never reaches the count hook.
//
// Why the child is safe to run in a multi-threaded parent (libtorch and the engine may own
// threads): after fork() only the forking thread exists in the child, and locks that other
// threads held stay locked there. The child therefore touches nothing but the Lua state it was
// handed (a copy of the parent's memory), the C library's malloc (glibc resets its arena locks in
// the child of fork), snprintf into buffers, clock_gettime and raw system calls (write, prctl,
// setrlimit, close_range, _exit). It never returns into the caller's frames: it ends with _exit,
// so no atexit handler, static destructor or stdio flush of the parent runs twice. Whatever else
// could still block in the child (a lock held at fork time that some library call takes) only
// makes it miss its deadline, and then the parent kills it like any other stalled program.
#include <lwm/stage.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace lwm::lua {

/// How a child run ended, as the parent saw it.
enum class ChildEnd {
  reported,     ///< the child sent its complete report
  deadline,     ///< it passed the wall-clock deadline of its phase and was killed (SIGKILL)
  died,         ///< it ended (a signal, an exit) before its report was complete
  bad_report,   ///< what it sent was malformed or longer than the limit; it was killed
  not_started,  ///< the pipe or fork() failed
};

struct ChildLimits {
  double phase_s = 1.0;          ///< wall-clock time each phase may take, grace included
  double cpu_s = 4.0;            ///< RLIMIT_CPU of the child, a backstop should the parent stall
  std::size_t extra_bytes = 0;   ///< address space the child may add to its parent's (RLIMIT_AS); 0: no limit
  std::size_t max_report_bytes = 1u << 20;  ///< longest report the parent accepts
};

/// The child's end of the pipe, handed to the body that runs in the child.
class ChildChannel {
 public:
  explicit ChildChannel(int fd) : fd_(fd) {}
  /// The phase in progress ended: the next one gets a deadline of its own.
  void next_phase();
  /// Sends the report; the child should end right after it.
  void report(const std::string& bytes);

 private:
  int fd_;
};

struct ChildRun {
  ChildEnd end = ChildEnd::not_started;
  int phases_done = 0;  ///< next_phase() marks received
  std::string report;   ///< when end == reported
  std::string detail;   ///< how it ended otherwise ("killed by signal 11 (Segmentation fault)", ...)
};

/// Forks. The child lowers its limits, runs `body` and ends with _exit(0); it dies with the
/// thread that forked it. The parent reads what the child sends and kills it when a phase
/// outlives limits.phase_s. Blocks until the child is gone; never throws.
ChildRun run_in_child(const ChildLimits& limits, const std::function<void(ChildChannel&)>& body);

// --- a compact wire form: little-endian integers, raw IEEE doubles ------------------------------

void put_u32(std::string& out, std::uint32_t v);
void put_f64(std::string& out, double v);

/// Reads what put_u32 / put_f64 wrote; `ok` turns false (and stays) at the first read past the end.
struct WireReader {
  const std::string& s;
  std::size_t at = 0;
  bool ok = true;
  std::uint32_t u32();
  double f64();
  std::string bytes(std::size_t n);
  bool done() const { return ok && at == s.size(); }
};

/// The compact form in which a child sends back a CallResult (a compile sends one with no
/// waypoints): ok, the feedback text, the waypoints as doubles.
std::string encode_call_result(const CallResult& r);
/// False when `bytes` is not one encoded CallResult of at most `max_waypoints` waypoints.
bool decode_call_result(const std::string& bytes, std::size_t max_waypoints, CallResult& out);

}  // namespace lwm::lua
