#include "pddl/sexpr.hpp"

namespace midas::pddl {
namespace {

// ASCII only, without the C library's locale-aware calls: the reader is a good part of `midas
// plan`'s own time on small problems (issue 2). The same sets as isspace and tolower in the "C"
// locale, which midas never leaves.
bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool ends_atom(char c) { return c == '(' || c == ')' || c == ';' || is_space(c); }
char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

}  // namespace

class SExprStream::Impl {
 public:
  Impl(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  SExpr read_top() {
    skip();
    if (at_end()) fail(line_, col_, "empty file: expected '(define ...)'");
    if (peek() != '(') fail(line_, col_, "expected '(' to start the definition");
    SExpr e = read(0);
    skip();
    if (!at_end()) fail(line_, col_, "unexpected text after the end of the definition");
    return e;
  }

  SExpr open_top() {
    skip();
    if (at_end()) fail(line_, col_, "empty file: expected '(define ...)'");
    if (peek() != '(') fail(line_, col_, "expected '(' to start the definition");
    return enter();
  }

  bool next(SExpr& out) {
    if (open_.empty()) return false;
    const SExpr& open = open_.back();
    skip();
    if (at_end()) fail(open.line, open.column, "unbalanced parenthesis: this '(' is never closed");
    if (peek() == ')') {
      advance();
      open_.pop_back();
      if (open_.empty()) {
        skip();
        if (!at_end()) fail(line_, col_, "unexpected text after the end of the definition");
      }
      return false;
    }
    out = read(static_cast<int>(open_.size()));
    return true;
  }

  std::string peek_head() {
    skip();
    if (at_end() || peek() != '(') return "";
    std::size_t p = pos_ + 1;
    while (p < text_.size() && (is_space(text_[p]) || text_[p] == ';')) {
      if (text_[p] == ';') {
        p = text_.find('\n', p);
        if (p == std::string_view::npos) return "";
      }
      ++p;
    }
    std::size_t start = p;
    while (p < text_.size() && !ends_atom(text_[p])) ++p;
    std::string head(text_.substr(start, p - start));
    for (char& ch : head) ch = lower(ch);
    return head;
  }

  SExpr open_list() {
    skip();
    if (at_end() || peek() != '(') fail(line_, col_, "expected '('");
    if (static_cast<int>(open_.size()) >= kMaxDepth) fail(line_, col_, "expressions nested too deeply");
    return enter();
  }

 private:
  SExpr enter() {
    SExpr e;
    e.is_list = true;
    e.line = line_;
    e.column = col_;
    advance();
    open_.push_back(e);
    return e;
  }

  [[noreturn]] void fail(int line, int col, const std::string& msg) const {
    throw InputError(Diagnostic{{file_, line, col}, msg});
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  void skip() {
    while (!at_end()) {
      char c = peek();
      if (c == ';') {
        std::size_t end = text_.find('\n', pos_);  // the comment's end: no newline before it
        if (end == std::string_view::npos) end = text_.size();
        col_ += static_cast<int>(end - pos_);
        pos_ = end;
      } else if (is_space(c)) {
        advance();
      } else {
        break;
      }
    }
  }

  SExpr read(int depth) {
    SExpr e;
    e.line = line_;
    e.column = col_;
    char c = peek();
    if (c == '(') {
      if (depth >= kMaxDepth) fail(line_, col_, "expressions nested too deeply");
      e.is_list = true;
      advance();
      for (;;) {
        skip();
        if (at_end()) fail(e.line, e.column, "unbalanced parenthesis: this '(' is never closed");
        if (peek() == ')') {
          e.end_line = line_;
          e.end_column = col_;
          advance();
          return e;
        }
        e.items.push_back(read(depth + 1));
      }
    }
    if (c == ')') fail(line_, col_, "unexpected ')'");
    // An atom holds no newline: its characters move the column only.
    std::size_t start = pos_;
    // A '?' starts a variable wherever it stands, as the reference planners read it:
    // "(aircraft?a)" is "(aircraft ?a)" (IPC's zenotravel).
    for (; !at_end() && !ends_atom(peek()) && (pos_ == start || peek() != '?'); ++pos_, ++col_) {
      unsigned char u = static_cast<unsigned char>(peek());
      if (u < 0x20 || u >= 0x7f) fail(line_, col_, "unexpected character in a name (PDDL names are ASCII)");
    }
    e.atom.assign(text_.substr(start, pos_ - start));
    for (char& ch : e.atom) ch = lower(ch);
    return e;
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  std::vector<SExpr> open_;  // the lists entered and not yet closed (their locations)
};

const std::string& SExpr::head() const {
  static const std::string empty;
  if (is_list && !items.empty() && items[0].is_atom()) return items[0].atom;
  return empty;
}

SExpr read_sexpr(std::string_view text, const std::string& file) { return SExprStream(text, file).read_whole(); }

SExprStream::SExprStream(std::string_view text, const std::string& file) : impl_(std::make_unique<Impl>(text, file)) {}
SExprStream::~SExprStream() = default;
SExpr SExprStream::open_top() { return impl_->open_top(); }
SExpr SExprStream::read_whole() { return impl_->read_top(); }
bool SExprStream::next(SExpr& out) { return impl_->next(out); }
std::string SExprStream::peek_head() { return impl_->peek_head(); }
SExpr SExprStream::open_list() { return impl_->open_list(); }

}  // namespace midas::pddl
