#!/usr/bin/env python3
"""Sorts ThreadSanitizer reports (the log_path files of a run) into those in
the project's code and those wholly inside uninstrumented libraries.

Debian's libgrpc, libgpr and libabsl are not built with ThreadSanitizer:
their synchronisation (absl's spinlocks and futexes, epoll wake-ups) is
invisible to it, so it reports races between gRPC's own threads in gRPC's
code. A data race counts as the project's when the first frame outside the
sanitizer runtime of either access is in the project's sources (a path
under SOURCE_DIR, not a build folder in it: the code protoc and grpc's
plugin generate, and gRPC's and protobuf's headers, run gRPC's hand-offs
between its threads, synchronised inside libgrpc); any other report (a
lock-order inversion, a mutex misuse) when any of its frames outside the
thread-creation stacks is. The project's fail the run (exit 1).
The others are counted by the function they stop in, and listed.

Usage: tsan_triage.py SOURCE_DIR LOG_FILE...
"""
import collections
import re
import sys


def access_tops(report):
    """The first non-runtime frame of each access stack of a report."""
    sections = re.split(r"\n\s*(?=(?:Previous )?(?:[Ww]rite|[Rr]ead|[Aa]tomic)[^\n]* at 0x)", report)
    tops = []
    for section in sections[1:]:
        stack = section.split("\n\n")[0]
        frames = [f for f in re.findall(r"#\d+ (.*)", stack) if "libtsan" not in f]
        tops.append(frames[0] if frames else "?")
    return tops


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    source_dir, logs = argv[1], argv[2:]
    ours, theirs = [], collections.Counter()
    for path in logs:
        text = open(path, errors="replace").read()
        for body, summary in re.findall(r"WARNING: ThreadSanitizer:(.*?)SUMMARY: ThreadSanitizer: ([^\n]*)",
                                        text, re.S):
            def project(frame):
                # The project's own sources: not the code generated from
                # proto/ into the build folder, nor gRPC's and protobuf's
                # headers, whose races are gRPC's hand-offs between its
                # threads (synchronised inside libgrpc, unseen).
                return re.search(r"\s" + re.escape(source_dir.rstrip("/")) + r"/(?!build)", frame) is not None
            if "data race" in body.split("\n", 1)[0]:
                is_ours = any(project(t) for t in access_tops(body))
            else:
                # A lock-order inversion, a mutex misuse, a signal: the
                # project's when any frame outside the thread-creation
                # stacks is the project's.
                kept = re.sub(r"\n\s*Thread T\d+[^\n]*created by.*?(?=\n\n|\Z)", "", body, flags=re.S)
                is_ours = any(project(f) for f in re.findall(r"#\d+ (.*)", kept))
            if is_ours:
                ours.append((path, summary, body))
            else:
                theirs[re.sub(r"\s*\(/[^)]*\)", "", summary)] += 1
    print(f"ThreadSanitizer: {len(logs)} log file(s), {len(ours)} report(s) in the project's code, "
          f"{sum(theirs.values())} inside uninstrumented libraries")
    for summary, n in theirs.most_common():
        print(f"  {n:4d}  {summary}")
    for path, summary, body in ours:
        print(f"\n=== {path}: {summary}\n{body}")
    return 1 if ours else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
