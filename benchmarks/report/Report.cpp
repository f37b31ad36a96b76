#include "Report.h"

#include "BenchmarkDatabase.h"
#include "MarkdownReport.h"
#include "ReportPlots.h"
#include "common/CommandLineSupport.h"

#include <filesystem>
#include <set>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace ompl_dirt::report
{
    namespace
    {
        /// `target` as the Markdown file at `markdown` should link it.
        std::string linkFrom(const std::string &markdown, const fs::path &target)
        {
            if (markdown.empty())
                return target.generic_string();
            const fs::path from = fs::absolute(fs::path(markdown)).parent_path();
            const fs::path relative =
                fs::absolute(target).lexically_normal().lexically_relative(from.lexically_normal());
            return relative.empty() ? target.generic_string() : relative.generic_string();
        }
    }  // namespace

    std::string makeReport(const ReportOptions &options)
    {
        const std::vector<Experiment> experiments = readBenchmarkDatabase(options.database);
        std::vector<PlotFiles> plots;
        if (!options.plots.empty())
        {
            std::error_code error;
            fs::create_directories(options.plots, error);
            if (!fs::is_directory(options.plots))
                throw std::runtime_error("cannot create the plot directory '" + options.plots + "'");
            std::set<std::string> used;
            for (const Experiment &experiment : experiments)
            {
                const std::string base = cli::slugOf(experiment.name, "experiment");
                std::string slug = base;
                for (int i = 2; used.count(slug) != 0; ++i)
                    slug = base + "-" + std::to_string(i);
                used.insert(slug);
                const fs::path bestCost = fs::path(options.plots) / (slug + "_best_cost.svg");
                const fs::path success = fs::path(options.plots) / (slug + "_success.svg");
                const std::vector<double> grid = timeGrid(experiment);
                plotBestCost(experiment, grid, bestCost.string());
                plotSuccess(experiment, grid, success.string());
                plots.push_back({linkFrom(options.markdown, bestCost), linkFrom(options.markdown, success)});
            }
        }
        return markdownFor(experiments, plots);
    }
}  // namespace ompl_dirt::report
