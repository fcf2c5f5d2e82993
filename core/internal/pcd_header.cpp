#include "core/internal/pcd_header.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/pcd_io.h"

namespace semloc::internal {
namespace {

Problem FileProblem(const std::filesystem::path& path, const std::string& expected) {
  return Problem{.file = path.string(), .expected = expected};
}

// The first number of `words`, or nullopt; `words` fails on anything but digits.
std::optional<std::uintmax_t> ReadCount(std::istringstream& words) {
  std::string token;
  if (!(words >> token) || token.empty() || token.size() > 19 ||
      token.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  return std::stoull(token);
}

// PCL's header parser does not stop at DATA: it goes on reading lines (skipping empty ones and
// comments) for as long as they start with a header keyword, so data whose bytes read as one
// ("\nFIELDS ...") is parsed as header, with sizes taken from the point data (a fuzzed file made
// it allocate 17 PB). Emulates that scan from the end of the header, to the first line that is
// not empty, a comment or a keyword.
bool DataLooksLikeHeader(std::ifstream& in, std::uintmax_t header_bytes) {
  const char* const kKeywords[] = {"VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
                                   "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  in.clear();
  in.seekg(static_cast<std::streamoff>(header_bytes));
  for (std::string line; std::getline(in, line);) {
    const std::size_t start = line.find_first_not_of(" \t\r\n\v\f");
    if (start == std::string::npos) continue;
    if (line[start] == '#') continue;
    for (const char* keyword : kKeywords) {
      if (line.compare(start, std::strlen(keyword), keyword) == 0) return true;
    }
    break;
  }
  in.clear();
  return false;
}

// What the header's lines say, up to DATA.
struct HeaderLines {
  std::vector<std::string> fields, types;
  std::vector<std::uintmax_t> sizes, counts;
  std::optional<std::uintmax_t> width, height, points;
  bool has_counts = false;
  std::string data;  // the DATA line's word; "" without a DATA line.
  std::uintmax_t header_bytes = 0;
};

// Reads the header's lines (at most 64), each keyword known and in PCL's order; problems are
// added with `problem`.
template <typename Report>
HeaderLines ReadHeaderLines(std::istream& in, Report&& problem) {
  HeaderLines h;
  const std::vector<std::string> kKeywords = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                              "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  std::string line;
  std::size_t last_keyword = 0;
  for (int lines = 0; h.data.empty() && lines < 64 && std::getline(in, line); ++lines) {
    h.header_bytes += line.size() + 1;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    const auto known = std::find(kKeywords.begin(), kKeywords.end(), key);
    if (known == kKeywords.end() ||
        static_cast<std::size_t>(known - kKeywords.begin()) < last_keyword) {
      problem(
          "a PCD header line (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, "
          "POINTS, DATA, in that order); line " +
          std::to_string(lines + 1) + " starts `" + key.substr(0, 40) + "`");
      break;
    }
    last_keyword = known - kKeywords.begin();
    std::string word;
    if (key == "FIELDS") {
      while (words >> word) h.fields.push_back(word);
    } else if (key == "TYPE") {
      while (words >> word) h.types.push_back(word);
    } else if (key == "SIZE" || key == "COUNT") {
      std::vector<std::uintmax_t>& list = key == "SIZE" ? h.sizes : h.counts;
      h.has_counts = h.has_counts || key == "COUNT";
      for (std::string token; words >> token;) {
        std::istringstream one(token);
        const auto value = ReadCount(one);
        if (!value) {
          problem(key + " values that are whole numbers; found `" + token.substr(0, 40) + "`");
          break;
        }
        list.push_back(*value);
      }
    } else if (key == "WIDTH") {
      h.width = ReadCount(words);
    } else if (key == "HEIGHT") {
      h.height = ReadCount(words);
    } else if (key == "POINTS") {
      h.points = ReadCount(words);
    } else if (key == "DATA") {
      words >> h.data;
      if (h.data.empty()) h.data = "(none)";
    }
  }
  return h;
}

}  // namespace

PcdHeaderSize CheckPcdHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(FileProblem(path, "a readable PCD file (cannot open it)"));
  std::vector<Problem> problems;
  auto problem = [&](const std::string& what) { problems.push_back(FileProblem(path, what)); };
  HeaderLines h = ReadHeaderLines(in, problem);
  if (!problems.empty()) throw InputError(std::move(problems));
  if (h.data.empty()) problem("a PCD header ending in a DATA line within 64 lines");
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed" && !h.data.empty()) {
    problem("DATA ascii, binary or binary_compressed; found `" + h.data.substr(0, 40) + "`");
  }
  if (h.fields.empty()) problem("a FIELDS line naming at least one field");
  if (!h.has_counts) h.counts.assign(h.fields.size(), 1);
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() ||
      h.counts.size() != h.fields.size()) {
    problem("as many SIZE, TYPE and COUNT values as FIELDS (" + std::to_string(h.fields.size()) +
            "); found " + std::to_string(h.sizes.size()) + ", " + std::to_string(h.types.size()) +
            " and " + std::to_string(h.counts.size()));
  }
  std::uintmax_t point_step = 0;
  for (std::size_t i = 0;
       i < h.fields.size() && i < h.sizes.size() && i < h.types.size() && i < h.counts.size();
       ++i) {
    const std::uintmax_t size = h.sizes[i];
    if ((size != 1 && size != 2 && size != 4 && size != 8) ||
        (h.types[i] != "I" && h.types[i] != "U" && h.types[i] != "F") ||
        (h.types[i] == "F" && size < 4) || h.counts[i] < 1 || h.counts[i] > 1024) {
      problem("field `" + h.fields[i].substr(0, 40) +
              "`: SIZE 1, 2, 4 or 8 (4 or 8 for TYPE F), "
              "TYPE I, U or F and COUNT 1 to 1024");
    }
    point_step += std::min<std::uintmax_t>(size, 8) * std::min<std::uintmax_t>(h.counts[i], 1024);
  }
  const auto limit = static_cast<std::uintmax_t>(kMaxPcdPoints);
  if (!h.width || !h.height || !h.points) {
    problem("WIDTH, HEIGHT and POINTS lines, each a whole number");
  } else if (*h.width <= limit && *h.height <= limit && *h.width * *h.height != *h.points) {
    problem("WIDTH x HEIGHT = POINTS; found " + std::to_string(*h.width) + " x " +
            std::to_string(*h.height) + " and " + std::to_string(*h.points));
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  const std::uintmax_t body = ec ? 0 : bytes - std::min(bytes, h.header_bytes);
  bool fits = *h.points <= limit && *h.width <= limit && *h.height <= limit;
  if (fits && h.data == "binary") fits = *h.points * point_step <= body;
  if (fits && h.data == "ascii") fits = *h.points <= body / 2;
  if (fits && h.data == "binary_compressed") {
    std::uint32_t sizes_of_data[2] = {0, 0};  // compressed, uncompressed.
    in.read(reinterpret_cast<char*>(sizes_of_data), sizeof(sizes_of_data));
    fits = in.gcount() == sizeof(sizes_of_data) &&
           sizes_of_data[0] <= body - sizeof(sizes_of_data) &&
           sizes_of_data[1] == *h.points * point_step;
  }
  if (fits && DataLooksLikeHeader(in, h.header_bytes)) {
    throw InputError(FileProblem(path,
                                 "point data after the DATA line; a line of it reads as a "
                                 "header keyword, which PCL's reader would parse as one"));
  }
  if (!fits) {
    throw InputError(FileProblem(path, "at most " + std::to_string(kMaxPcdPoints) +
                                           " points, and no more than the file holds: its header "
                                           "says " +
                                           std::to_string(*h.points) + " in " +
                                           std::to_string(bytes) + " bytes"));
  }
  return {.width = *h.width,
          .height = *h.height,
          .data_offset = h.header_bytes,
          .data_type = h.data == "ascii"    ? 0
                       : h.data == "binary" ? 1
                                            : 2};
}

}  // namespace semloc::internal
