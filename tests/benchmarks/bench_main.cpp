// Benchmarks: prints timings of the engine's hot paths.
#include <iostream>

int main() {
  std::cout << "indicial benchmarks\n";
  return 0;
}
