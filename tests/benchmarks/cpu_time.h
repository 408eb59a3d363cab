// The clocks of the benchmark programs: medians of CPU time over repeats, so that other load on
// the machine counts little.
#pragma once

#include <algorithm>
#include <ctime>
#include <functional>
#include <vector>

// The median process CPU time of `repeats` calls of `run`, in seconds.
inline double median_cpu_seconds(int repeats, const std::function<void()>& run) {
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const std::clock_t start = std::clock();
    run();
    seconds.push_back(static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

// The CPU time of the calling thread, in milliseconds.
inline double thread_cpu_milliseconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

// The median CPU time of the calling thread over `repeats` calls of `run`, in milliseconds.
inline double median_thread_cpu_milliseconds(int repeats, const std::function<void()>& run) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const double start = thread_cpu_milliseconds();
    run();
    times.push_back(thread_cpu_milliseconds() - start);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}
