#include <CLI/CLI.hpp>
int main(int argc, char** argv) {
  CLI::App app{"hongsim"};
  CLI11_PARSE(app, argc, argv);
}
