// The source revision the binaries were built from: the short git revision
// of HEAD, with "-dirty" when tracked files were modified, or "unknown"
// outside a git checkout. Computed at every build (cmake/GitRevision.cmake),
// not when cmake was configured, so an incremental build is never stale.
// Written into models' metadata.yaml and the server's ServerInfo.
#ifndef FLOORWATCH_CORE_COMMON_VERSION_H_
#define FLOORWATCH_CORE_COMMON_VERSION_H_

namespace floorwatch {

const char* GitRevision();

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_COMMON_VERSION_H_
