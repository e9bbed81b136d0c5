#include "server/auth.h"

#include <filesystem>
#include <fstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace floorwatch::server {

absl::StatusOr<std::set<std::string>> LoadTokensFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    // A folder opens as a stream that reads nothing ("no token").
    return absl::InvalidArgumentError(absl::StrCat("tokens file ", path, ": not a regular file"));
  }
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("tokens file ", path, ": cannot open"));
  std::set<std::string> tokens;
  std::string line;
  while (std::getline(in, line)) {
    const std::string t(absl::StripAsciiWhitespace(line));
    if (t.empty() || t[0] == '#') continue;
    tokens.insert(t);
  }
  if (tokens.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("tokens file ", path, ": no token"));
  }
  return tokens;
}

grpc::Status CheckBearerToken(const std::set<std::string>& tokens,
                              const std::multimap<grpc::string_ref, grpc::string_ref>& metadata) {
  if (tokens.empty()) return grpc::Status::OK;
  auto range = metadata.equal_range("authorization");
  for (auto it = range.first; it != range.second; ++it) {
    const std::string value(it->second.data(), it->second.size());
    constexpr char kPrefix[] = "Bearer ";
    if (absl::StartsWithIgnoreCase(value, kPrefix) &&
        tokens.count(std::string(absl::StripAsciiWhitespace(value.substr(sizeof(kPrefix) - 1)))) >
            0) {
      return grpc::Status::OK;
    }
  }
  return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                      "missing or unknown bearer token (metadata 'authorization: Bearer <token>')");
}

}  // namespace floorwatch::server
