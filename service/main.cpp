// The indicial binary: the service and every computation from the command line.
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: indicial <command> [options]\n";
    return 2;
  }
  std::cerr << "indicial: unknown command '" << argv[1] << "'\n";
  return 2;
}
