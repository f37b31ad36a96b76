#include "ReportCommandLine.h"

#include "common/CommandLineSupport.h"

#include <string>
#include <vector>

namespace po = boost::program_options;

namespace ompl_dirt::report_tool
{
    using cli::UsageError;

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        options.add_options()("markdown", po::value<std::string>()->value_name("OUT.md"),
                              "also write the Markdown to OUT.md");
        options.add_options()("help,h", "print this help and exit");
        return options;
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        po::options_description all = optionsDescription();
        all.add_options()("database", po::value<std::vector<std::string>>());
        po::positional_options_description positionals;
        positionals.add("database", -1);
        const po::variables_map vm = cli::parseFlags(argc, argv, all, positionals);
        CommandLine line;
        if (vm.count("help"))
        {
            line.help = true;
            return line;
        }
        if (const auto markdown = cli::flagText(vm, "markdown"))
            line.markdown = cli::requireNonEmpty("markdown", *markdown, "path");
        const std::vector<std::string> databases =
            vm.count("database") ? vm["database"].as<std::vector<std::string>>() : std::vector<std::string>();
        if (databases.empty())
            throw UsageError("no database given (usage: " + std::string(kProgram) +
                             " DB [--markdown OUT.md])");
        if (databases.size() > 1)
            throw UsageError("more than one database: '" + databases[0] + "' and '" + databases[1] + "'");
        line.database = databases.front();
        if (!line.markdown.empty())
            cli::requireParentDirectory("markdown", line.markdown);
        return line;
    }
}  // namespace ompl_dirt::report_tool
