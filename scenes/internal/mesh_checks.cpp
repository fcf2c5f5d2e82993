#include "scenes/internal/mesh_checks.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/text_file.h"

namespace semloc::scenes::internal {
namespace {

namespace fs = std::filesystem;

// A whole number of at most 18 digits, or -1.
long long ParseCount(const std::string& word) {
  if (word.empty() || word.size() > 18 || word.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(word);
}

// One statement of an OBJ or MTL file as assimp sees it: assimp ends a line at any of \r, \n,
// \0 and \f (its IsLineEnd), so a check that split at \n alone would read a statement hidden
// behind a NUL as part of a comment. `line` counts \n only, as an editor would.
struct Statement {
  std::string_view text;
  long long line = 0;
};

std::vector<Statement> Statements(const std::string& text) {
  std::vector<Statement> statements;
  long long line = 1;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const bool end = i == text.size() || text[i] == '\r' || text[i] == '\n' || text[i] == '\0' ||
                     text[i] == '\f';
    if (!end) continue;
    if (i > start) statements.push_back({std::string_view(text).substr(start, i - start), line});
    if (i < text.size() && text[i] == '\n') ++line;
    start = i + 1;
  }
  return statements;
}

std::string_view SkipBlanks(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  return first == std::string_view::npos ? std::string_view() : text.substr(first);
}

// A stream, not `"`" + std::string`: GCC 12 misreads that as an overflow (-Wstringop-overflow).
std::string Quote(std::string_view text) {
  std::ostringstream quoted;
  quoted << '`' << text.substr(0, 40) << (text.size() > 40 ? "…" : "") << '`';
  return quoted.str();
}

// Checks a PLY header before assimp reads it: assimp's PLY reader reserves memory for the
// counts it declares (its own invalid/OutOfMemory files keep it busy for minutes) and loops
// without end on an element line without a count. The counts must be whole numbers no larger
// than the file's byte size, and end_header come within kMaxPlyHeaderLines lines. Other lines
// are left to assimp, which skips what it does not know (Blender writes a bare "Created by"
// line).
constexpr int kMaxPlyHeaderLines = 1000;
std::optional<std::string> CheckPlyHeader(std::istream& in, long long size) {
  std::string line;
  for (int n = 0; n < kMaxPlyHeaderLines && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string first, second, third;
    words >> first >> second >> third;
    if (n == 0) {
      if (first != "ply" || !second.empty()) return "a PLY file starting with the line `ply`";
    } else if (first == "end_header") {
      return std::nullopt;
    } else if (first == "format") {
      if (second != "ascii" && second != "binary_little_endian" && second != "binary_big_endian")
        return "a PLY format of ascii, binary_little_endian or binary_big_endian";
    } else if (first == "element") {
      const long long count = ParseCount(third);
      if (second.empty() || count < 0) {
        return "a PLY element line `element NAME COUNT` (line " + std::to_string(n + 1) + ")";
      }
      if (count > size) {
        return "header declares " + std::to_string(count) + " elements but the file has only " +
               std::to_string(size) + " bytes";
      }
    }
  }
  return "a PLY header ending in `end_header` within " + std::to_string(kMaxPlyHeaderLines) +
         " lines";
}

// The same for OFF: the first line that is not the OFF keyword or a comment gives the counts
// "vertices faces edges", whole numbers no larger than the file's byte size.
std::optional<std::string> CheckOffHeader(std::istream& in, long long size) {
  std::string line;
  for (int n = 0; n < 64 && std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first[0] == '#' || first.find("OFF") != std::string::npos) continue;
    words.clear();
    words.str(line);
    for (std::string word; words >> word;) {
      if (word[0] == '#') break;
      const long long count = ParseCount(word);
      if (count < 0) return "OFF counts `vertices faces edges` as whole numbers";
      if (count > size) {
        return "header declares " + std::to_string(count) + " elements but the file has only " +
               std::to_string(size) + " bytes";
      }
    }
    return std::nullopt;
  }
  return "OFF counts `vertices faces edges` within 64 lines";
}

// The MTL files an OBJ's `mtllib` statements name, as assimp looks for them: the rest of the
// statement appended to the OBJ's folder as text (so `/x.mtl` is inside it; assimp keeps
// trailing blanks; each word is tried too), and the OBJ's own name with .mtl, which assimp
// falls back to (assimp pushes the OBJ's folder, which semloc always names, so a name is never
// read from the working directory). Only files that exist.
std::vector<fs::path> MaterialLibraries(const fs::path& obj,
                                        const std::vector<Statement>& statements) {
  std::vector<std::string> names;
  for (const Statement& statement : statements) {
    const std::string_view rest = SkipBlanks(statement.text);
    if (rest.substr(0, 6) != "mtllib") continue;
    const std::string named(SkipBlanks(rest.substr(6)));
    names.push_back(named);
    std::istringstream words(named);
    for (std::string word; words >> word;) names.push_back(word);
  }
  std::vector<fs::path> libraries;
  const auto add = [&](const fs::path& path) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec) &&
        std::find(libraries.begin(), libraries.end(), path) == libraries.end()) {
      libraries.push_back(path);
    }
  };
  for (const std::string& name : names) {
    if (name.empty()) continue;
    add(fs::path(obj.parent_path().string() + "/" + name));
  }
  add(fs::path(obj).replace_extension(".mtl"));
  return libraries;
}

// Every index of an OBJ face, line or point must refer to an element defined before it
// (1-based, or negative from the last one): assimp 5.2's OBJ reader indexes its arrays with
// texture-coordinate and normal indices unchecked and crashed on one past the end. Elements are
// counted only where assimp counts them (a keyword at the start of its line), indices checked
// on every f, l or p line, so the check never passes what assimp would misread.
std::optional<std::string> CheckObjIndices(const std::vector<Statement>& statements) {
  long long counts[3] = {0, 0, 0};  // v, vt, vn so far.
  for (const Statement& statement : statements) {
    std::istringstream words{std::string(statement.text)};
    std::string first;
    words >> first;
    const bool at_start = statement.text.substr(0, first.size()) == first;
    if (at_start && first == "v") ++counts[0];
    if (at_start && first == "vt") ++counts[1];
    if (at_start && first == "vn") ++counts[2];
    if (first != "f" && first != "l" && first != "p") continue;
    for (std::string corner; words >> corner;) {
      std::istringstream parts(corner);
      int kind = 0;
      for (std::string part; kind < 3 && std::getline(parts, part, '/'); ++kind) {
        if (part.empty()) continue;
        long long index = 0;
        const bool number = part.size() <= 18 &&
                            part.find_first_not_of("-0123456789") == std::string::npos &&
                            part.find('-', 1) == std::string::npos && part != "-";
        if (number) index = std::stoll(part);
        if (!number || index == 0 || index > counts[kind] || index < -counts[kind]) {
          const char* const kKinds[] = {"vertices", "texture coordinates", "normals"};
          return "OBJ indices that refer to elements defined before them; line " +
                 std::to_string(statement.line) + " has " + Quote(part) + " with " +
                 std::to_string(counts[kind]) + " " + kKinds[kind] + " so far";
        }
      }
    }
  }
  return std::nullopt;
}

// Assimp 5.2's MTL reader writes a texture statement (map_Kd, bump, ...) into the current
// material without checking there is one, and there is none before the first `newmtl`: a SEGV.
// Stricter than that one case on purpose: no MTL writer puts statements before `newmtl`, or
// indents it.
std::optional<Problem> CheckMtlStatements(const std::string& text) {
  for (const Statement& statement : Statements(text)) {
    const std::string_view rest = SkipBlanks(statement.text);
    if (rest.empty() || rest[0] == '#') continue;
    // Assimp skips the blanks before a statement except on the file's first line, so only a
    // `newmtl` at the start of its line is sure to count.
    const std::string_view line = statement.text;
    if (line.substr(0, 6) == "newmtl" && (line.size() == 6 || line[6] == ' ' || line[6] == '\t'))
      return std::nullopt;
    return Problem{.line = static_cast<int>(std::min<long long>(statement.line, INT32_MAX)),
                   .value = Quote(line),
                   .expected =
                       "MTL statements only after a `newmtl NAME` line that starts its "
                       "line (assimp would write this one into no material)"};
  }
  return std::nullopt;
}

}  // namespace

std::optional<Problem> CheckMeshFile(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  std::optional<std::string> problem;
  if (extension == ".obj") {
    const std::string text = ReadTextFile(path);
    const std::vector<Statement> statements = Statements(text);
    problem = CheckObjIndices(statements);
    if (!problem) {
      for (const fs::path& library : MaterialLibraries(path, statements)) {
        if (auto in_library = CheckMtlStatements(ReadTextFile(library))) {
          in_library->file = library.lexically_normal().string();
          return in_library;
        }
      }
    }
  } else if (extension == ".off" || extension == ".ply") {
    std::error_code ec;
    const auto size = static_cast<long long>(fs::file_size(path, ec));
    std::ifstream in(path, std::ios::binary);
    problem = extension == ".ply" ? CheckPlyHeader(in, size) : CheckOffHeader(in, size);
  }
  if (!problem) return std::nullopt;
  return Problem{.file = path.string(), .expected = *problem};
}

}  // namespace semloc::scenes::internal
