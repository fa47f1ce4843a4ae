#include "world/binding.hpp"

#include <map>
#include <set>
#include <unordered_map>

#include "common/files.hpp"
#include "common/yaml_node.hpp"

namespace midas::world {
namespace {

std::string q(std::string_view s) { return "'" + std::string(s) + "'"; }

// PDDL names are case-insensitive; midas's parser keeps them lowercase.
std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// A query's row diagnostics beyond this many are counted, not listed: one wrong objects query
// would otherwise make every later row an error.
constexpr int kRowErrorsShown = 5;

// A PDDL name: a letter, then letters, digits, '-' or '_' (the parser's rule, lowercase or not).
bool pddl_name(std::string_view s) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (s.empty() || !letter(s[0])) return false;
  for (char c : s)
    if (!letter(c) && !(c >= '0' && c <= '9') && c != '-' && c != '_') return false;
  return true;
}

class BindingReader {
 public:
  BindingReader(std::string_view text, const std::string& file) : text_(text), file_(file) {
    std::size_t at = 0;
    while (at <= text.size()) {
      std::size_t nl = text.find('\n', at);
      lines_.push_back(text.substr(at, nl == std::string_view::npos ? std::string_view::npos : nl - at));
      if (nl == std::string_view::npos) break;
      at = nl + 1;
    }
  }

  Binding read() {
    Binding b;
    b.file = file_;
    const yaml::Node root = yaml::parse(text_, file_, 32);  // a syntax error throws here
    if (!root.is_map()) {
      throw InputError(Diagnostic{root.defined() && root.mark().line >= 0 ? mark(root.mark()) : SourceLocation{file_, 1, 1},
                                  "a binding file is a YAML mapping with 'objects', 'predicates' and 'functions'"});
    }
    for (auto it = root.entries().begin(); it != root.entries().end(); ++it) {
      std::string key = it->first.is_scalar() ? it->first.scalar() : "";
      if (key == "objects") section(it->second, "objects", b.objects);
      else if (key == "predicates") section(it->second, "predicates", b.predicates);
      else if (key == "functions") section(it->second, "functions", b.functions);
      else report(it->first.mark(), "unknown section " + q(key) + " (a binding has objects, predicates, functions)");
    }
    if (!errors_.empty()) throw InputError(std::move(errors_));
    return b;
  }

 private:
  SourceLocation mark(const yaml::Mark& m) const { return SourceLocation{file_, m.line + 1, m.column + 1}; }
  void report(const yaml::Mark& m, std::string message) { errors_.push_back({mark(m), std::move(message)}); }

  void section(const yaml::Node& n, const char* what, std::vector<BindingQuery>& out) {
    if (n.is_null()) return;
    if (!n.is_map()) {
      report(n.mark(), std::string("'") + what + "' maps names to SPARQL queries");
      return;
    }
    std::set<std::string> seen;
    for (auto it = n.entries().begin(); it != n.entries().end(); ++it) {
      if (!it->first.is_scalar()) {
        report(it->first.mark(), std::string("a name of '") + what + "' should be a plain name");
        continue;
      }
      std::string name = it->first.scalar();
      if (!seen.insert(name).second) {
        report(it->first.mark(), q(name) + " is given twice in '" + what + "'");
        continue;
      }
      if (!it->second.is_scalar() || it->second.scalar().empty()) {
        report(it->second.mark(), "the query of " + q(name) + " should be the text of a SPARQL query");
        continue;
      }
      BindingQuery bq;
      bq.name = name;
      bq.sparql = it->second.scalar();
      bq.key = mark(it->first.mark());
      layout(it->second.mark(), bq);
      out.push_back(std::move(bq));
    }
  }

  // Where the scalar's text lies in the file, so that a position in the query maps back.
  void layout(const yaml::Mark& m, BindingQuery& bq) const {
    bq.at = mark(m);
    if (m.line < 0 || static_cast<std::size_t>(m.line) >= lines_.size()) return;
    std::string_view line = lines_[static_cast<std::size_t>(m.line)];
    std::string_view from = m.column >= 0 && static_cast<std::size_t>(m.column) < line.size() ? line.substr(m.column) : "";
    if (!from.empty() && from[0] == '|') {
      // The content begins on the next line that is not blank; its indentation is the block's.
      for (std::size_t l = static_cast<std::size_t>(m.line) + 1; l < lines_.size(); ++l) {
        std::string_view t = lines_[l];
        std::size_t ind = t.find_first_not_of(' ');
        if (ind == std::string_view::npos) continue;
        bq.layout = BindingQuery::Layout::Literal;
        bq.indent = static_cast<int>(ind);
        bq.at = SourceLocation{file_, static_cast<int>(l) + 1, static_cast<int>(ind) + 1};
        return;
      }
      return;
    }
    // A plain scalar written on one line reads exactly as the file has it.
    if (!from.empty() && from[0] != '"' && from[0] != '\'' && from[0] != '>' &&
        bq.sparql.find('\n') == std::string::npos && from.substr(0, bq.sparql.size()) == bq.sparql)
      bq.layout = BindingQuery::Layout::OneLine;
  }

  std::string_view text_;
  std::string file_;
  std::vector<std::string_view> lines_;
  std::vector<Diagnostic> errors_;
};

// Binding one query's rows into the problem.
class Binder {
 public:
  Binder(const pddl::Domain& d, const HomeGraph& g, const Binding& b) : d_(d), g_(g), b_(b) {}

  pddl::Problem run() {
    p_.domain_name = d_.name;
    p_.minimize_total_cost = d_.total_cost_function >= 0;
    p_.objects = d_.constants;
    for (std::size_t i = 0; i < p_.objects.size(); ++i) index_[p_.objects[i].name] = static_cast<int>(i);
    for (const BindingQuery& bq : b_.objects) objects(bq), flush_rows(bq, "type " + q(bq.name));
    for (const BindingQuery& bq : b_.predicates) predicate(bq), flush_rows(bq, "predicate " + q(bq.name));
    for (const BindingQuery& bq : b_.functions) function(bq), flush_rows(bq, "function " + q(bq.name));
    if (!errors_.empty()) throw InputError(std::move(errors_));
    return std::move(p_);
  }

 private:
  void report(const SourceLocation& at, std::string message) { errors_.push_back({at, std::move(message)}); }

  // A row's problem: listed for the first few rows of a query, then counted (flush_rows).
  void row_error(const BindingQuery& bq, std::string message) {
    if (++row_errors_ <= kRowErrorsShown) report(bq.at, std::move(message));
  }
  void flush_rows(const BindingQuery& bq, const std::string& what) {
    if (row_errors_ > kRowErrorsShown)
      report(bq.at, "the query of " + what + ": " + std::to_string(row_errors_ - kRowErrorsShown) +
                        " more problem(s) in its rows, not listed");
    row_errors_ = 0;
  }

  // The query's rows, or nullopt when it is malformed (reported at its position in the file).
  std::optional<QueryResult> run(const BindingQuery& bq, const std::string& what) {
    try {
      return g_.query(bq.sparql, b_.file);
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics())
        report(bq.locate(d.where.line, d.where.column), "the query of " + what + ": " + d.message);
      return std::nullopt;
    }
  }

  static std::string row_text(const QueryResult& r, std::size_t i) {
    std::string s = "row " + std::to_string(i + 1) + " (";
    for (std::size_t k = 0; k < r.variables.size(); ++k)
      s += (k ? ", ?" : "?") + r.variables[k] + " = " + (r.rows[i][k].kind == GraphTerm::Kind::Unbound ? "unbound" : r.rows[i][k].text());
    return s + ")";
  }

  static std::string variables_text(const QueryResult& r) {
    std::string s;
    for (const std::string& v : r.variables) s += (s.empty() ? "?" : " ?") + v;
    return s.empty() ? "none" : s;
  }

  static std::string type_names(const pddl::Domain& d, const std::vector<int>& types) {
    std::string s;
    for (int t : types) s += (s.empty() ? "" : " or ") + d.types[static_cast<std::size_t>(t)].name;
    return s.empty() ? "object" : s;
  }

  void objects(const BindingQuery& bq) {
    int type = d_.find_type(lower(bq.name));
    std::string what = "type " + q(bq.name);
    if (type < 0) {
      std::string known;
      for (const pddl::Type& t : d_.types) known += (known.empty() ? "" : ", ") + t.name;
      report(bq.key, "the domain declares no type " + q(bq.name) + " (its types: " + known + ")");
      return;
    }
    std::optional<QueryResult> r = run(bq, what);
    if (!r) return;
    if (r->is_boolean || r->variables.size() != 1) {
      report(bq.at, "the query of " + what + " should select one variable, the objects; it selects " +
                        (r->is_boolean ? std::string("nothing (ASK)") : variables_text(*r)));
      return;
    }
    for (std::size_t i = 0; i < r->rows.size(); ++i) {
      const GraphTerm& t = r->rows[i][0];
      if (t.kind != GraphTerm::Kind::Iri) {
        row_error(bq, "the query of " + what + ", " + row_text(*r, i) + ": an object is named by an IRI, not " +
                          (t.kind == GraphTerm::Kind::Unbound ? "left unbound" : "by a literal or blank node"));
        continue;
      }
      if (!pddl_name(t.name)) {
        row_error(bq, "the query of " + what + ", " + row_text(*r, i) + ": " + q(t.name) +
                          " is not a PDDL name (a letter, then letters, digits, '-' or '_')");
        continue;
      }
      std::string name = lower(t.name);
      auto [it, fresh] = index_.emplace(name, static_cast<int>(p_.objects.size()));
      if (!fresh) {
        const pddl::TypedName& o = p_.objects[static_cast<std::size_t>(it->second)];
        if (o.types != std::vector<int>{type})
          row_error(bq, "the query of " + what + ", " + row_text(*r, i) + ": object " + q(t.name) + " is already of type " +
                            type_names(d_, o.types) + (it->second < static_cast<int>(d_.constants.size()) ? " (a constant of the domain)" : ""));
        continue;
      }
      p_.objects.push_back(pddl::TypedName{name, {type}, bq.at});
    }
  }

  // The object indices of a row's first `n` values, checked against `params`; nullopt (reported) if any is wrong.
  std::optional<std::vector<int>> arguments(const BindingQuery& bq, const std::string& what, const QueryResult& r,
                                            std::size_t i, const std::vector<pddl::TypedName>& params) {
    std::vector<int> out;
    bool ok = true;
    for (std::size_t k = 0; k < params.size(); ++k) {
      const GraphTerm& t = r.rows[i][k];
      std::string head = "the query of " + what + ", " + row_text(r, i) + ": ?" + r.variables[k] + " ";
      if (t.kind == GraphTerm::Kind::Unbound) {
        row_error(bq, head + "is unbound");
        ok = false;
        continue;
      }
      if (t.kind != GraphTerm::Kind::Iri) {
        row_error(bq, head + "is " + (t.kind == GraphTerm::Kind::Literal ? "a literal" : "a blank node") +
                          ", not an object");
        ok = false;
        continue;
      }
      auto it = index_.find(lower(t.name));
      if (it == index_.end()) {
        row_error(bq, head + "names " + q(t.name) + ", which is not an object of the problem (no objects query gives it)");
        ok = false;
        continue;
      }
      const pddl::TypedName& o = p_.objects[static_cast<std::size_t>(it->second)];
      if (!d_.fits(o.types, params[k].types)) {
        row_error(bq, head + "names " + q(t.name) + " of type " + type_names(d_, o.types) + ", but argument " +
                          std::to_string(k + 1) + " is of type " + type_names(d_, params[k].types));
        ok = false;
        continue;
      }
      out.push_back(it->second);
    }
    if (!ok) return std::nullopt;
    return out;
  }

  void predicate(const BindingQuery& bq) {
    int pi = d_.find_predicate(lower(bq.name));
    std::string what = "predicate " + q(bq.name);
    if (pi < 0) {
      report(bq.key, "the domain declares no predicate " + q(bq.name));
      return;
    }
    const pddl::Predicate& decl = d_.predicates[static_cast<std::size_t>(pi)];
    std::optional<QueryResult> r = run(bq, what);
    if (!r) return;
    if (decl.params.empty()) {
      if (!r->is_boolean) {
        report(bq.at, "predicate " + q(bq.name) + " has no arguments: its query should be an ASK query");
        return;
      }
      if (r->answer) add_atom(pddl::Atom{pi, {}, bq.at});
      return;
    }
    if (r->is_boolean || r->variables.size() != decl.params.size()) {
      report(bq.at, "predicate " + q(bq.name) + " takes " + std::to_string(decl.params.size()) +
                        " argument(s); its query should select as many variables, in order, but selects " +
                        (r->is_boolean ? std::string("none (ASK)") : variables_text(*r)));
      return;
    }
    for (std::size_t i = 0; i < r->rows.size(); ++i) {
      std::optional<std::vector<int>> args = arguments(bq, what, *r, i, decl.params);
      if (!args) continue;
      pddl::Atom a{pi, {}, bq.at};
      for (int o : *args) a.args.push_back(pddl::Term{false, o});
      add_atom(std::move(a));
    }
  }

  void add_atom(pddl::Atom a) {
    std::vector<int> key{a.predicate};
    for (const pddl::Term& t : a.args) key.push_back(t.index);
    if (atoms_.insert(std::move(key)).second) p_.init.push_back(std::move(a));  // a fact holds once
  }

  void function(const BindingQuery& bq) {
    int fi = d_.find_function(lower(bq.name));
    std::string what = "function " + q(bq.name);
    if (fi < 0) {
      report(bq.key, "the domain declares no function " + q(bq.name));
      return;
    }
    if (fi == d_.total_cost_function) {
      report(bq.key, "(total-cost) is the plan's cost, counted from 0: the binding gives it no value");
      return;
    }
    const pddl::Function& decl = d_.functions[static_cast<std::size_t>(fi)];
    std::optional<QueryResult> r = run(bq, what);
    if (!r) return;
    if (r->is_boolean || r->variables.size() != decl.params.size() + 1) {
      report(bq.at, "function " + q(bq.name) + " takes " + std::to_string(decl.params.size()) +
                        " argument(s); its query should select them in order, then the value (" +
                        std::to_string(decl.params.size() + 1) + " variables), but selects " +
                        (r->is_boolean ? std::string("none (ASK)") : variables_text(*r)));
      return;
    }
    for (std::size_t i = 0; i < r->rows.size(); ++i) {
      std::optional<std::vector<int>> args = arguments(bq, what, *r, i, decl.params);
      const GraphTerm& v = r->rows[i].back();
      std::optional<std::int64_t> value = v.integer();
      if (!value || *value < 0) {
        row_error(bq, "the query of " + what + ", " + row_text(*r, i) + ": the value ?" + r->variables.back() +
                          " should be a non-negative whole number (action costs are integers)");
        continue;
      }
      if (!args) continue;
      pddl::FunctionValue key{fi, *args};
      auto [it, fresh] = p_.function_values.emplace(key, *value);
      if (!fresh && it->second != *value)
        row_error(bq, "the query of " + what + ", " + row_text(*r, i) + ": a second value for the same arguments (" +
                          std::to_string(it->second) + " before)");
    }
  }

  const pddl::Domain& d_;
  const HomeGraph& g_;
  const Binding& b_;
  pddl::Problem p_;
  std::unordered_map<std::string, int> index_;
  std::set<std::vector<int>> atoms_;
  std::vector<Diagnostic> errors_;
  int row_errors_ = 0;
};

}  // namespace

SourceLocation BindingQuery::locate(int line, int column) const {
  if (line <= 0) return at;
  switch (layout) {
    case Layout::Literal: return SourceLocation{at.file, at.line + line - 1, indent + std::max(1, column)};
    case Layout::OneLine:
      if (line == 1) return SourceLocation{at.file, at.line, at.column + std::max(1, column) - 1};
      return at;
    case Layout::Other: break;
  }
  return at;
}

Binding parse_binding(std::string_view text, const std::string& file) { return BindingReader(text, file).read(); }

Binding load_binding(const std::string& path) { return parse_binding(read_file(path), path); }

pddl::Problem bind(const pddl::Domain& domain, const HomeGraph& graph, const Binding& binding) {
  return Binder(domain, graph, binding).run();
}

}  // namespace midas::world
