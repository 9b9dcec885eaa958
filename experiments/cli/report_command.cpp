// `stepwise report [--out DIR] [--quick]`: the default suite, its tables and
// its figures.
#include <CLI/CLI.hpp>
#include <csignal>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "experiments/data_paths.hpp"
#include "experiments/output/interrupts.hpp"
#include "experiments/output/output_files.hpp"
#include "experiments/output/progress.hpp"
#include "experiments/report_suite.hpp"
#include "experiments/request.hpp"
#include "figure_scripts.hpp"
#include "flags.hpp"

namespace stepwise {
namespace {

struct ReportArguments {
  std::string out = "report/out";
  bool quick = false;
  bool quiet = false;
  bool no_figures = false;
};

// Render the figures and the page; the folder after "--", so that a name
// like --help is a folder, not an option.
void render_figures(const std::filesystem::path& out, bool quiet) {
  std::vector<std::string> arguments;
  if (quiet) arguments.push_back("--quiet");
  arguments.insert(arguments.end(), {"--", out.string()});
  if (const int status = run_figure_script("make_figures.py", arguments); status > 0)
    throw std::runtime_error("rendering the figures failed: make_figures.py exited with " +
                             std::to_string(status));
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArguments>();
  CLI::App* command = app.add_subcommand(
      "report", "Run the default experiment suite, write its tables and render its figures");
  command->add_option("--out", args->out, "Output folder")->capture_default_str();
  command->add_flag("--quick", args->quick, "A smaller suite (fewer points), for tests");
  command->add_flag("--quiet", args->quiet, "No progress on stderr");
  command->add_flag("--no-figures", args->no_figures, "Write the tables only");
  command->callback([args] {
    const std::filesystem::path out = args->out;
    OutputFolder check(out);  // refuse an unwritable folder before any work
    const std::vector<SuitePart> suite = report_suite(args->quick);
    Progress progress(static_cast<int>(suite.size()), args->quiet);
    for (const SuitePart& part : suite) {
      progress.start(part.description);
      part.run(out / part.folder);
    }
    progress.finish();
    std::cout << "tables: " << suite.size() << " experiments under " << out.string() << std::endl;
    if (!args->no_figures) render_figures(out, args->quiet);
    if (std::filesystem::exists(out / "index.html"))
      std::cout << "report: " << (out / "index.html").string() << "\n";
  });
}

}  // namespace stepwise
