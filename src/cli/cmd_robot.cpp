// `midas robot check DIR`: reads a robot package and checks its files against each other,
// listing every problem at once (file:line:col, with the line and a caret); exit 0 when sound,
// 2 otherwise. `midas robot examples DIR`: the requests the package understands, one per line.
#include <iostream>
#include <map>

#include "cli/command.hpp"
#include "common/files.hpp"
#include "package/robot_package.hpp"

namespace {

using namespace midas;

// The problems with their source lines; a file that cannot be read again is quoted without.
void print_problems(const std::vector<Diagnostic>& problems) {
  std::map<std::string, std::string> sources;
  for (const Diagnostic& d : problems) {
    const std::string& file = d.where.file;
    if (!file.empty() && !sources.count(file)) {
      try {
        sources[file] = read_file(file);
      } catch (const std::exception&) {
        sources[file] = "";
      }
    }
    std::cerr << format_diagnostic(d, file.empty() ? std::string_view{} : std::string_view(sources[file])) << "\n";
  }
}

package::RobotPackage load(const std::string& dir) {
  try {
    return package::load_robot_package(dir);
  } catch (const InputError& e) {
    print_problems(e.diagnostics());
    std::cerr << "midas robot: " << e.diagnostics().size() << " problem" << (e.diagnostics().size() == 1 ? "" : "s")
              << " in " << dir << "\n";
    throw cli::Exit{cli::kInputError};
  }
}

cli::Runner setup(CLI::App& app) {
  app.require_subcommand(1);
  auto dir = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand("check", "check a robot package: every problem of its files, at once");
  check->add_option("DIR", *dir, "the package's folder")->required();
  CLI::App* examples = app.add_subcommand("examples", "print the requests the package understands, one per line");
  examples->add_option("DIR", *dir, "the package's folder")->required();
  return [check, examples, dir]() -> int {
    package::RobotPackage pkg = load(*dir);
    if (check->parsed()) {
      std::vector<Diagnostic> problems = package::check_robot_package(pkg);
      if (!problems.empty()) {
        print_problems(problems);
        std::cerr << "midas robot check: " << problems.size() << " problem" << (problems.size() == 1 ? "" : "s")
                  << " in " << *dir << "\n";
        return cli::kInputError;
      }
      std::cout << *dir << ": robot " << pkg.robot.name << ", " << pkg.domain.actions.size() << " operators, "
                << pkg.robot.components.size() << " components, " << pkg.requests.requests.size()
                << " kinds of request: no problem found\n";
      return cli::kOk;
    }
    pddl::Problem home = package::home_problem(pkg, "(and)");
    for (const std::string& r : package::example_requests(pkg.requests, package::slot_values(pkg, home),
                                                          package::home_values(pkg)))
      std::cout << r << "\n";
    return cli::kOk;
  };
}

const midas::cli::Registrar reg{{"robot", "Check a robot package, or list the requests it understands", setup, 45}};

}  // namespace
