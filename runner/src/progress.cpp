#include "parkstack/runner/progress.hpp"

#include <unistd.h>

namespace parkstack::runner {

namespace {
constexpr double kLivePeriod_s = 0.2;   // a terminal line is redrawn this often
constexpr double kPlainPeriod_s = 5.0;  // a log gets a line this often
}  // namespace

Progress::Progress(std::size_t total, std::size_t already_done, bool quiet, std::FILE* out)
    : total_(total), skipped_(already_done), quiet_(quiet), live_(::isatty(::fileno(out)) != 0), out_(out),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {
  if (!quiet_ && skipped_ > 0) std::fprintf(out_, "bench: %zu of %zu runs already in the results file, resuming\n", skipped_, total_ + skipped_);
}

void Progress::add(const RunRecord& r) {
  ++done_;
  found_ += r.found();
  if (r.pass) {
    ++judged_;
    passed_ += *r.pass;
  }
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() >= (live_ ? kLivePeriod_s : kPlainPeriod_s)) {
    last_print_ = now;
    print(false);
  }
}

void Progress::finish() {
  if (done_ > 0) print(true);
}

void Progress::print(bool final_line) {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  char pass[32] = "-";
  if (judged_ > 0) std::snprintf(pass, sizeof pass, "%.1f%%", 100.0 * static_cast<double>(passed_) / static_cast<double>(judged_));
  std::fprintf(out_, "%sbench: %zu/%zu runs, %.1f runs/s, ETA %.0f s, found %.1f%%, pass %s%s", live_ ? "\r" : "", done_,
               total_, rate, eta, 100.0 * static_cast<double>(found_) / static_cast<double>(done_), pass,
               live_ && !final_line ? "   " : "\n");
  std::fflush(out_);
}

}  // namespace parkstack::runner
