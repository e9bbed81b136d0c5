// Bearer-token authentication from call metadata, and the tokens file.
//
//   FW_ASSIGN_OR_RETURN(std::set<std::string> tokens, LoadTokensFile("/etc/floorwatch/tokens"));
//   grpc::Status s = CheckBearerToken(tokens, ctx->client_metadata());
//
// Tokens file: one token per line; blank lines and lines starting with '#'
// are ignored; surrounding whitespace is trimmed. Clients send the metadata
// `authorization: Bearer <token>`.
#ifndef FLOORWATCH_SERVER_AUTH_H_
#define FLOORWATCH_SERVER_AUTH_H_

#include <map>
#include <set>
#include <string>

#include <grpcpp/grpcpp.h>

#include "absl/status/statusor.h"

namespace floorwatch::server {

// NOT_FOUND when unreadable; INVALID_ARGUMENT when it holds no token.
absl::StatusOr<std::set<std::string>> LoadTokensFile(const std::string& path);

// OK when `tokens` is empty (auth off) or the metadata carries a known
// bearer token; UNAUTHENTICATED otherwise (the message does not echo it).
grpc::Status CheckBearerToken(const std::set<std::string>& tokens,
                              const std::multimap<grpc::string_ref, grpc::string_ref>& metadata);

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_AUTH_H_
