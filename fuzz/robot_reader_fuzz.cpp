// libFuzzer target for the robot-file reader (docs/robot-file.md) and, for every
// input that reads, the whole derivation (kedyn::generate).
//
// Contract under test: a bad robot file is reported as kedyn::RobotFileError,
// and only as that. Any other exception, a crash, a hang or a sanitizer
// report is a bug.
//
// Only RobotFileError is caught. Any other exception finds no handler, so the
// C++ runtime calls std::terminate before unwinding: libstdc++ prints
// "terminate called after throwing an instance of 'T'  what(): ...", abort()
// follows, and libFuzzer's stack trace still shows the throw site.
//
// Two more oracles on the output, which `kedyn generate` writes as is: a
// kernel that cannot compile after `kedyn check` said ok is a bug too.
//  * no non-finite constant printed as `inf` or `nan` in the code;
//  * the header's leading comment block (robot name, description) stays a
//    comment: every line before the first preprocessor line starts with //.
//
// Build: see fuzz/CMakeLists.txt; run: scripts/fuzz.sh.
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "model/error.hpp"
#include "model/read_robot.hpp"
#include "pipeline.hpp"

namespace {

// A RobotFileError must be printable and point into the file (or nowhere: 0:0).
void check_error(const kedyn::RobotFileError& e) {
  const std::string f = e.formatted();
  if (f.rfind(e.file() + ":", 0) != 0 || e.pos().line < 0 || e.pos().col < 0) {
    std::fprintf(stderr, "\n==kedyn-fuzz== BUG: malformed error location: %s\n", f.c_str());
    std::abort();
  }
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The emitted C++ must not contain the tokens inf or nan (fmt's spelling of
// non-finite doubles) outside comments and string literals, unless a
// parameter of that name makes them legitimate (p.inf).
void check_kernel_text(const kedyn::Model& model, const std::string& text, const char* which) {
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    std::string code;  // the line without comment and string literals
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      if (!quoted && line.compare(i, 2, "//") == 0) break;
      if (line[i] == '"') quoted = !quoted;
      code += quoted ? ' ' : line[i];
    }
    for (const char* word : {"inf", "nan"}) {
      bool is_parameter = false;
      for (const auto& p : model.parameters) is_parameter = is_parameter || p.name == word;
      if (is_parameter) continue;
      const std::string w = word;
      for (size_t at = code.find(w); at != std::string::npos; at = code.find(w, at + 1)) {
        const bool starts = at == 0 || !ident_char(code[at - 1]);
        const bool ends = at + w.size() == code.size() || !ident_char(code[at + w.size()]);
        if (starts && ends) {
          std::fprintf(stderr, "\n==kedyn-fuzz== BUG: the emitted %s contains a non-finite constant '%s':\n%s\n",
                       which, word, line.c_str());
          std::abort();
        }
      }
    }
    begin = end + 1;
  }
}

void check_header_comment(const std::string& header) {
  size_t begin = 0;
  while (begin < header.size() && header[begin] != '#') {
    size_t end = header.find('\n', begin);
    if (end == std::string::npos) end = header.size();
    if (header.compare(begin, 2, "//") != 0) {
      std::fprintf(stderr, "\n==kedyn-fuzz== BUG: the emitted header's leading comment is broken by:\n%s\n",
                   header.substr(begin, end - begin).c_str());
      std::abort();
    }
    begin = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  try {
    const kedyn::Model model = kedyn::read_robot_text(text, "fuzz.yaml", &warnings);
    const kedyn::Generated g = kedyn::generate(model, kedyn::GenerateOptions{}, "fuzz.yaml");
    check_header_comment(g.kernel.header);
    check_kernel_text(model, g.kernel.header, "header");
    check_kernel_text(model, g.kernel.source, "source");
  } catch (const kedyn::RobotFileError& e) {
    check_error(e);
  }
  return 0;
}
