// A main() for a fuzz harness built without libFuzzer (gcc, the ordinary build): runs
// LLVMFuzzerTestOneInput on every file named on the command line (folders: every file in them),
// so the inputs kept in tests/fuzz/regressions/ are tests. `--random N SEED` also runs N inputs of
// 64..1024 pseudo-random bytes (SplitMix64 from SEED), a quick smoke run.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void run_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::fprintf(stderr, "replay: %s (%zu bytes)\n", p.string().c_str(), bytes.size());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--random" && i + 2 < argc) {
      const long n = std::stol(argv[i + 1]);
      std::uint64_t state = std::stoull(argv[i + 2]);
      i += 2;
      for (long k = 0; k < n; ++k) {
        std::vector<std::uint8_t> bytes(64 + splitmix(state) % 961);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(splitmix(state));
        LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
      }
      std::fprintf(stderr, "replay: %ld random inputs\n", n);
      continue;
    }
    const std::filesystem::path p(a);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file()) run_file(e.path());
    } else {
      run_file(p);
    }
  }
  return 0;
}
