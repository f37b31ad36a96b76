#pragma once

// What the flag fuzz targets share: a fuzz input as a command line, and the contract of a tool's parse function.

#include "common/CommandLineSupport.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_dirt::fuzz
{
    /// The input as argv: argv[0] is the program, then one word per run of bytes between NUL or newline bytes
    /// (empty words included: "" is an argument a shell can pass). argv[argc] is a null pointer, as main() gets it.
    class FuzzCommandLine
    {
    public:
        FuzzCommandLine(const char *program, const std::uint8_t *data, std::size_t size) : words_{program}
        {
            std::string word;
            for (std::size_t i = 0; i < size; ++i)
            {
                const char c = static_cast<char>(data[i]);
                if (c == '\0' || c == '\n')
                {
                    words_.push_back(word);
                    word.clear();
                }
                else
                    word += c;
            }
            if (!word.empty())
                words_.push_back(word);
            for (std::string &w : words_)
                pointers_.push_back(w.data());
            pointers_.push_back(nullptr);
        }
        FuzzCommandLine(const FuzzCommandLine &) = delete;
        FuzzCommandLine &operator=(const FuzzCommandLine &) = delete;

        int argc() const
        {
            return static_cast<int>(words_.size());
        }
        char **argv()
        {
            return pointers_.data();
        }

    private:
        std::vector<std::string> words_;
        std::vector<char *> pointers_;
    };

    /// Runs `parse(argc, argv)` on the input as a command line. It may return or throw cli::UsageError or one of
    /// `UserErrors` (the exceptions the tool reports as the user's to fix); any other exception leaves this function
    /// uncaught, which libFuzzer reports as a crash.
    template <class... UserErrors, class Parse>
    int fuzzCommandLine(const char *program, const std::uint8_t *data, std::size_t size, Parse parse)
    {
        FuzzCommandLine line(program, data, size);
        try
        {
            parse(line.argc(), line.argv());
        }
        catch (const cli::UsageError &)
        {
        }
        catch (const std::exception &e)
        {
            if (!(false || ... || (dynamic_cast<const UserErrors *>(&e) != nullptr)))
                throw;
        }
        return 0;
    }
}  // namespace ompl_dirt::fuzz
