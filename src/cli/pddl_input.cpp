#include "cli/pddl_input.hpp"

#include <chrono>
#include <iostream>
#include <map>

#include "cli/command.hpp"
#include "common/files.hpp"
#include "pddl/parser.hpp"

namespace midas::cli {
namespace {

// The sources read so far, so that diagnostics can quote them.
std::map<std::string, std::string>& sources() {
  static std::map<std::string, std::string> all;
  return all;
}

void print(const Diagnostic& d, const char* severity) {
  auto it = sources().find(d.where.file);
  std::cerr << format_diagnostic(d, it == sources().end() ? std::string_view{} : it->second, severity) << "\n";
}

}  // namespace

void report_input_error(const InputError& e) {
  for (const auto& d : e.diagnostics()) print(d, "error");
  throw Exit{kInputError};
}

PddlInput load_pddl(const std::string& domain_path, const std::string& problem_path, bool quiet) {
  PddlInput in;
  try {
    auto& src = sources();
    src[domain_path] = read_file(domain_path, kMaxPddlBytes);
    src[problem_path] = read_file(problem_path, kMaxPddlBytes);
    auto t0 = std::chrono::steady_clock::now();
    in.domain = pddl::parse_domain(src[domain_path], domain_path);
    in.problem = pddl::parse_problem(in.domain, src[problem_path], problem_path);
    in.parse_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (const InputError& e) {
    report_input_error(e);
  }
  if (!quiet) {
    for (const auto& w : in.domain.warnings) print(w, "warning");
    for (const auto& w : in.problem.warnings) print(w, "warning");
  }
  return in;
}

}  // namespace midas::cli
