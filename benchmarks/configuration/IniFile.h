#pragma once

// The INI-style text of an OMPL.app benchmark configuration file, as lines of "[section]" and "key = value": each
// entry keeps the line it came from, so that every error about it can name the file, the line and the key. What the
// keys mean is BenchmarkConfig.h's.

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark_tool
{
    struct IniEntry
    {
        std::string key;    ///< the text before the first '=', blanks trimmed
        std::string value;  ///< the text after it, blanks trimmed (may be empty)
        unsigned int line = 0;
    };

    struct IniSection
    {
        std::string name;  ///< between the brackets, blanks trimmed
        unsigned int line = 0;
        std::vector<IniEntry> entries;  ///< in file order
    };

    struct IniFile
    {
        std::string path;  ///< as given, for messages
        std::string text;  ///< the whole file, as read
        std::vector<IniSection> sections;  ///< in file order; a name may repeat

        /// "<path>:<line>", the place an error names.
        std::string at(unsigned int line) const;
    };

    /// The largest configuration file read (bytes): a benchmark is described in a few dozen lines.
    constexpr std::size_t kMaxIniFileBytes = 1 << 20;

    /// Parses `text`. Blank lines and lines whose first non-blank character is '#' or ';' are skipped, and '#'
    /// ends a line's content anywhere (as boost::program_options reads OMPL.app's files); a '\r' before the line
    /// break is dropped. Throws cli::UsageError "<path>:<line>: ..." for a key before the first section, a line
    /// that is neither "[section]" nor "key = value", an empty key or section name, or a NUL byte.
    IniFile parseIni(const std::string &text, const std::string &path);

    /// parseIni() of the file `path`; cli::UsageError when it cannot be read or is larger than kMaxIniFileBytes.
    IniFile readIniFile(const std::string &path);
}  // namespace ompl_dirt::benchmark_tool
