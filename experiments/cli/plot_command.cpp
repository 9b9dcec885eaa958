// `stepwise plot RUN_DIR... [--out FILE_BASE] [--title TEXT]`: the figure
// that fits the tables a run wrote, whatever its folder is called, as PDF,
// SVG and PNG (report/plot_runs.py).
#include <CLI/CLI.hpp>
#include <filesystem>

#include "commands.hpp"
#include "figure_scripts.hpp"
#include "flags.hpp"
#include "integrators/usage_error.hpp"

namespace stepwise {

void add_plot_command(CLI::App& app) {
  auto folders = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto title = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "plot",
      "Draw the figure of run folders (convergence, work-precision, stability, region, simulate, "
      "solve): FILE_BASE.pdf, .svg and .png");
  command->add_option("folders", *folders, "Output folders of stepwise runs")->required();
  command->add_option("--out", *out, "File name without extension (default: FOLDER/plot)");
  command->add_option("--title", *title, "The figure's title, instead of the one from the tables");
  command->add_flag("--quiet", *quiet, "Print nothing but errors");
  command->callback([folders, out, title, quiet] {
    for (const std::string& folder : *folders)
      if (std::error_code error; !std::filesystem::is_directory(folder, error))
        throw UsageError("no run folder '" + folder + "'");
    std::vector<std::string> arguments;
    if (*quiet) arguments.push_back("--quiet");
    if (!out->empty()) arguments.insert(arguments.end(), {"--out", *out});
    if (!title->empty()) arguments.insert(arguments.end(), {"--title", *title});
    // The folders after "--", so that a folder named like an option is a folder
    arguments.push_back("--");
    arguments.insert(arguments.end(), folders->begin(), folders->end());
    const int status = run_figure_script("plot_runs.py", arguments);
    if (status == 2) throw UsageError("no figure drawn (the reason is above)");
    if (status != 0 && status != -1)
      throw std::runtime_error("plot_runs.py failed with exit status " + std::to_string(status));
  });
}

}  // namespace stepwise
