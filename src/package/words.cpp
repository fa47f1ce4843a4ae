#include "package/words.hpp"

#include <algorithm>
#include <cctype>

#include "common/yaml_reader.hpp"
#include "package/request_text.hpp"

namespace midas::package {
namespace {

using text::lower;

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// A parameter's name without its '?', lower case: PDDL names ignore case.
std::string bare(std::string_view p) { return lower(!p.empty() && p.front() == '?' ? p.substr(1) : p); }

// The {?param}s of a sentence in order, each with its offset; reports an unclosed brace or one
// that holds no ?name.
struct Hole {
  std::string param;  // bare
  std::size_t from, to;
};
std::vector<Hole> holes(std::string_view text, const SourceLocation& where, std::vector<Diagnostic>* problems) {
  std::vector<Hole> out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '{') continue;
    std::size_t end = text.find('}', i);
    SourceLocation at = where;
    at.column += static_cast<int>(i);
    if (end == std::string_view::npos) {
      if (problems) problems->push_back({at, "this '{' is not closed"});
      return out;
    }
    std::string_view inside = text.substr(i + 1, end - i - 1);
    if (inside.size() < 2 || inside.front() != '?') {
      if (problems)
        problems->push_back({at, "{" + std::string(inside) + "} names no parameter: write a parameter of the operator as {?name}"});
    } else {
      out.push_back({bare(inside), i, end + 1});
    }
    i = end;
  }
  return out;
}

}  // namespace

std::string Words::object(std::string_view name, std::string_view fallback) const {
  if (auto it = objects.find(lower(name)); it != objects.end()) return it->second;
  if (!fallback.empty()) return std::string(fallback);
  std::string out(name);
  std::replace(out.begin(), out.end(), '-', ' ');
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

Words read_words(std::string_view text, const std::string& file) {
  YamlReader y(text, file);
  Words w;
  w.file = file;
  const yaml::Node& root = y.root();
  std::vector<Diagnostic> problems;
  if (y.mapping(root, "the words file")) {
    y.keys(root, {"objects", "operators"}, "the words file");
    if (const yaml::Node& objects = root["objects"]; y.mapping(objects, "objects")) {
      for (const auto& kv : objects.entries()) {
        std::optional<std::string> name = y.text(kv.first, "an object's name");
        std::optional<std::string> said = y.text(kv.second, "the words for an object");
        if (!name || !said) continue;
        if (said->empty()) y.report(kv.second, "the words for " + quoted(*name) + " are empty");
        w.objects[lower(*name)] = *said;
        w.object_where[lower(*name)] = y.at(kv.first);
      }
    }
    if (const yaml::Node& ops = root["operators"]; y.mapping(ops, "operators")) {
      for (const auto& kv : ops.entries()) {
        std::optional<std::string> name = y.text(kv.first, "an operator's name");
        if (!name || !y.mapping(kv.second, "operator " + quoted(*name))) continue;
        y.keys(kv.second, {"person", "engineer"}, "operator " + quoted(*name));
        OperatorWords o;
        o.where = y.at(kv.first);
        for (auto [key, into] : {std::pair{"person", &o.person}, std::pair{"engineer", &o.engineer}}) {
          const yaml::Node& n = kv.second[key];
          if (!n) {
            y.report(kv.second, "operator " + quoted(*name) + " has no '" + key + "' sentence");
            continue;
          }
          if (std::optional<std::string> t = y.text(n, std::string("the ") + key + " sentence")) {
            into->text = *t;
            into->where = y.at(n);
            // Unquoted scalars start at the node; a quote moves the text one column on.
            if (n.quoted()) into->where.column += 1;
            holes(into->text, into->where, &problems);
          }
        }
        w.operators[lower(*name)] = std::move(o);
      }
    }
  }
  for (Diagnostic& d : problems) y.report(d.where, std::move(d.message));
  y.finish();
  return w;
}

std::vector<Diagnostic> check_words(const Words& words, const pddl::Domain& domain) {
  std::vector<Diagnostic> out;
  for (const auto& [op, o] : words.operators) {
    const std::string& name = op;  // a structured binding cannot be captured in C++17
    auto a = std::find_if(domain.actions.begin(), domain.actions.end(),
                          [&](const pddl::Action& x) { return lower(x.name) == name; });
    if (a == domain.actions.end()) {
      out.push_back({o.where, "words for operator " + quoted(name) + ", which the domain does not have"});
      continue;
    }
    std::vector<std::string> params;
    for (const pddl::TypedName& p : a->params) params.push_back(bare(p.name));
    for (const Sentence* s : {&o.person, &o.engineer})
      for (const Hole& h : holes(s->text, s->where, nullptr))
        if (std::find(params.begin(), params.end(), h.param) == params.end()) {
          SourceLocation at = s->where;
          at.column += static_cast<int>(h.from);
          std::string known;
          for (const std::string& p : params) known += (known.empty() ? "?" : ", ?") + p;
          out.push_back({at, "{?" + h.param + "} is no parameter of " + quoted(name) + " (its parameters: " +
                                 (known.empty() ? "none" : known) + ")"});
        }
  }
  return out;
}

std::string say(const Words& words, const pddl::Domain& domain, std::string_view action,
                const std::vector<std::string>& args, Audience audience,
                const std::map<std::string, std::string, std::less<>>& labels) {
  auto o = words.operators.find(lower(action));
  auto a = std::find_if(domain.actions.begin(), domain.actions.end(),
                        [&](const pddl::Action& x) { return lower(x.name) == lower(action); });
  if (o == words.operators.end() || a == domain.actions.end()) return "";
  const Sentence& s = audience == Audience::Person ? o->second.person : o->second.engineer;
  std::string out;
  std::size_t done = 0;
  for (const Hole& h : holes(s.text, s.where, nullptr)) {
    out += s.text.substr(done, h.from - done);
    done = h.to;
    for (std::size_t i = 0; i < a->params.size() && i < args.size(); ++i)
      if (bare(a->params[i].name) == h.param) {
        auto label = labels.find(args[i]);
        out += audience == Audience::Person ? words.object(args[i], label == labels.end() ? "" : label->second) : args[i];
      }
  }
  return out + s.text.substr(done);
}

}  // namespace midas::package
