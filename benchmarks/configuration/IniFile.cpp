#include "configuration/IniFile.h"

#include "common/CommandLineSupport.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace ompl_dirt::benchmark_tool
{
    namespace
    {
        std::string trimmed(const std::string &text)
        {
            const std::size_t first = text.find_first_not_of(" \t");
            if (first == std::string::npos)
                return "";
            return text.substr(first, text.find_last_not_of(" \t") - first + 1);
        }
    }  // namespace

    std::string IniFile::at(unsigned int line) const
    {
        return path + ":" + std::to_string(line);
    }

    IniFile parseIni(const std::string &text, const std::string &path)
    {
        IniFile file;
        file.path = path;
        file.text = text;
        const auto fail = [&file](unsigned int line, const std::string &problem) {
            throw cli::UsageError(file.at(line) + ": " + problem);
        };
        std::istringstream in(text);
        std::string raw;
        for (unsigned int number = 1; std::getline(in, raw); ++number)
        {
            if (raw.find('\0') != std::string::npos)
                fail(number, "a NUL byte: not a text file");
            if (!raw.empty() && raw.back() == '\r')
                raw.pop_back();
            const std::string line = trimmed(raw.substr(0, raw.find('#')));
            if (line.empty() || line.front() == ';')
                continue;
            if (line.front() == '[')
            {
                if (line.back() != ']')
                    fail(number, "expected '[section]', found '" + line + "'");
                const std::string name = trimmed(line.substr(1, line.size() - 2));
                if (name.empty())
                    fail(number, "a section without a name, '" + line + "'");
                file.sections.push_back({name, number, {}});
                continue;
            }
            const std::size_t equals = line.find('=');
            if (equals == std::string::npos)
                fail(number, "expected 'key = value' or '[section]', found '" + line + "'");
            const std::string key = trimmed(line.substr(0, equals));
            if (key.empty())
                fail(number, "a value without a key, '" + line + "'");
            if (file.sections.empty())
                fail(number, key + ": a key before the first section; put it under [problem], [benchmark] or "
                                   "[planner]");
            file.sections.back().entries.push_back({key, trimmed(line.substr(equals + 1)), number});
        }
        return file;
    }

    IniFile readIniFile(const std::string &path)
    {
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error))
            throw cli::UsageError("--config: no configuration file '" + path + "'");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw cli::UsageError("--config: cannot open '" + path + "'");
        std::string text(kMaxIniFileBytes + 1, '\0');
        in.read(text.data(), static_cast<std::streamsize>(text.size()));
        if (in.bad())
            throw cli::UsageError("--config: cannot read '" + path + "'");
        text.resize(static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxIniFileBytes)
            throw cli::UsageError("--config: '" + path + "' is larger than " + std::to_string(kMaxIniFileBytes) +
                                  " bytes: not a benchmark configuration");
        return parseIni(text, path);
    }
}  // namespace ompl_dirt::benchmark_tool
