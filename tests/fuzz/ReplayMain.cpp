// The main() of a fuzz target in a build without libFuzzer: runs LLVMFuzzerTestOneInput once on every file named
// on the command line and on every regular file of every directory named (in name order), so that the normal test
// suite replays the seed corpus and the regression cases. A finding aborts, as it would under libFuzzer.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace
{
    namespace fs = std::filesystem;

    /// The files `argument` names: itself, or a directory's regular files sorted. Empty when it names nothing.
    std::vector<fs::path> inputsOf(const fs::path &argument)
    {
        std::error_code error;
        if (!fs::is_directory(argument, error))
            return fs::is_regular_file(argument, error) ? std::vector<fs::path>{argument} : std::vector<fs::path>{};
        std::vector<fs::path> files;
        for (const fs::directory_entry &entry : fs::directory_iterator(argument, error))
            if (entry.is_regular_file(error))
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        return files;
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: " << argv[0] << " FILE_OR_DIRECTORY...\n";
        return 2;
    }
    std::size_t replayed = 0;
    for (int i = 1; i < argc; ++i)
    {
        const std::vector<fs::path> files = inputsOf(argv[i]);
        if (files.empty())
        {
            std::cerr << argv[0] << ": error: no input in '" << argv[i] << "'\n";
            return 1;
        }
        for (const fs::path &file : files)
        {
            std::ifstream in(file, std::ios::binary);
            const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
            if (!in.good() && !in.eof())
            {
                std::cerr << argv[0] << ": error: cannot read '" << file.string() << "'\n";
                return 1;
            }
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
            ++replayed;
        }
    }
    std::cout << "replayed " << replayed << " inputs\n";
    return 0;
}
