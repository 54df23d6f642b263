// Replays files through the fuzz harness without libFuzzer (the corpus and
// crash reproducers as a ctest in every build): each input must be read or
// rejected with an InputError. Any other exception fails the run; a crash or
// sanitizer report ends it, after naming the input.
//
//   fuzz_replay_<format> PATH...   (a directory: every regular file in it)
//
// TetGen inputs are "<.node> NUL <.ele>"; a file X.node with an X.ele beside
// it (the tests/data/bad pairs) is joined so, and that X.ele is not fed alone.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool has_partner(const fs::path& path, const char* from, const char* to) {
    if (path.extension() != from) return false;
    fs::path other = path;
    other.replace_extension(to);
    return fs::is_regular_file(other);
}

#if defined(DMO_FUZZ_FORMAT_tetgen)
constexpr bool kTetgen = true;
#else
constexpr bool kTetgen = false;
#endif

// The bytes to feed for `path`, or false when it is fed as part of another file.
bool input_of(const fs::path& path, std::string& data) {
    if (kTetgen && has_partner(path, ".ele", ".node")) return false;
    if (kTetgen && has_partner(path, ".node", ".ele")) {
        fs::path ele = path;
        ele.replace_extension(".ele");
        data = slurp(path) + '\0' + slurp(ele);
        return true;
    }
    data = slurp(path);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        const fs::path arg = argv[i];
        if (fs::is_directory(arg)) {
            for (const auto& entry : fs::directory_iterator(arg))
                if (entry.is_regular_file()) files.push_back(entry.path());
        } else if (fs::is_regular_file(arg)) {
            files.push_back(arg);
        } else {
            std::cerr << argv[0] << ": " << arg.string() << ": no such file or directory\n";
            return 2;
        }
    }
    std::sort(files.begin(), files.end());
    std::size_t fed = 0, failed = 0;
    for (const fs::path& path : files) {
        std::string data;
        if (!input_of(path, data)) continue;
        std::cout << path.string() << std::endl;  // flushed: names the input if it crashes
        try {
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
        } catch (const std::exception& e) {
            std::cout << "  FAIL: not an InputError: " << e.what() << '\n';
            ++failed;
        } catch (...) {
            std::cout << "  FAIL: unknown exception\n";
            ++failed;
        }
        ++fed;
    }
    std::cout << fed << " inputs replayed, " << failed << " failed\n";
    if (fed == 0) std::cerr << argv[0] << ": no inputs\n";
    return fed == 0 || failed > 0 ? 1 : 0;
}
