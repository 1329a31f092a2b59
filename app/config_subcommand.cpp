#include "app/config_subcommand.h"

#include <iostream>

#include "config/config_error.h"
#include "config/parameter_table.h"
#include "config/pipeline_config.h"
#include "config/run_configuration.h"
#include "report/exit_code.h"

namespace hsvsim::app {

ConfigSubcommand::ConfigSubcommand(CLI::App& app)
    : cmd_(app.add_subcommand(
          "config", "Print the resolved configuration (--dump) or the parameter table (--list)")) {
  cmd_->add_flag("--dump", dump_, "The complete resolved configuration as JSON");
  cmd_->add_flag("--list", list_,
                 "Every parameter: key, default, unit, allowed values, description");
  cmd_->add_flag("--markdown", markdown_, "With --list: as a Markdown table");
  cmd_->add_option("--config", config_file_, "Configuration file (JSON)");
  cmd_->add_option("--set", settings_, "Override a configuration key: key=value");
}

int ConfigSubcommand::execute() {
  if (dump_ == list_) {
    std::cerr << "hsvsim: config needs exactly one of --dump and --list\n";
    return report::kExitUsage;
  }
  if (list_) {
    if (!config_file_.empty() || !settings_.empty()) {
      std::cerr << "hsvsim: config --list lists the defaults; --config and --set go with --dump\n";
      return report::kExitUsage;
    }
    std::cout << config::formatParameterTable(markdown_);
    return report::kExitOk;
  }
  if (markdown_) {
    std::cerr << "hsvsim: --markdown goes with --list\n";
    return report::kExitUsage;
  }
  try {
    std::cout
        << config::dumpPipelineConfig(config::loadConfiguration(config_file_, settings_)).dump(2)
        << "\n";
  } catch (const config::ConfigError& e) {
    std::cerr << "hsvsim: " << e.what() << "\n";
    return report::kExitUsage;
  }
  return report::kExitOk;
}

}  // namespace hsvsim::app
