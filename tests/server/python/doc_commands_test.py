#!/usr/bin/python3
"""The command-line examples of docs/service.md, checked on a real server.

Usage (ctest runs it):
  doc_commands_test.py grpcurl TEST_SERVER PROTO_DIR OUT_DIR DOC
  doc_commands_test.py buf     TEST_SERVER PROTO_DIR OUT_DIR DOC

grpcurl: grpcurl is not installable here, so each `grpcurl` line of the
doc's "## grpcurl" block is parsed the way grpcurl parses its arguments
(Go flags before the positional ones; `-d @` = standard input), every
name it uses (services, methods, messages, also those in the comments) is
resolved through the server's reflection service, each request's JSON is
parsed into the request type built from the reflected descriptors, and the
call is made with Python grpcio (generic calls, no generated stubs).

buf: every `buf curl` line of the "### The same with buf curl" block is run
as written with the buf CLI (from $FLOORWATCH_BUF, PATH or
out/tools/node_modules/.bin); exit 77 (ctest: skipped) when there is none,
exit 1 when FLOORWATCH_REQUIRE_BUF=1 (as CI sets it).

Both replace the address 127.0.0.1:50051 and the site lab_b by the test
server's, and write the doc's here-documents (frame.json, patrol.json) into
a scratch folder that is the commands' working directory.
"""
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import unittest

MODE, TEST_SERVER, PROTO_DIR, OUT_DIR, DOC = sys.argv[1:6]
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import testlib  # noqa: E402

DOC_ADDRESS = "127.0.0.1:50051"
DOC_SITE = "lab_b"
TEST_SITE = "home"  # the test server's site


def find_buf():
    for candidate in (os.environ.get("FLOORWATCH_BUF"), shutil.which("buf"),
                      os.path.join(os.path.dirname(DOC), "..", "out", "tools", "node_modules",
                                   ".bin", "buf")):
        if candidate and os.access(candidate, os.X_OK):
            return os.path.abspath(candidate)
    return None


if MODE == "buf" and find_buf() is None:
    # CI installs buf (.ci/run) and sets FLOORWATCH_REQUIRE_BUF=1, so there a
    # missing buf fails instead of passing as skipped.
    required = os.environ.get("FLOORWATCH_REQUIRE_BUF") == "1"
    print("buf not found ($FLOORWATCH_BUF, PATH, out/tools/node_modules/.bin): "
          + ("FLOORWATCH_REQUIRE_BUF=1, failing" if required else "skipped") + "; "
          "npm install --prefix out/tools @bufbuild/buf@1.75.0")
    sys.exit(1 if required else 77)

testlib.generate_stubs(PROTO_DIR, OUT_DIR)
import grpc  # noqa: E402
from google.protobuf import descriptor_pb2, descriptor_pool, json_format  # noqa: E402
from google.protobuf import message_factory  # noqa: E402
from grpc_reflection_v1alpha import reflection_pb2, reflection_pb2_grpc  # noqa: E402


# ---------------------------------------------------------------- the doc

def sh_block(text, heading, which=0):
    """The `which`-th (0 = first) ```sh block after the line `heading`, as lines."""
    at = text.index("\n" + heading + "\n")
    for _ in range(which + 1):
        at = text.index("```sh\n", at) + len("```sh\n")
    body = text[at:]
    return body[:body.index("```\n")].splitlines()


def parse_block(lines):
    """(commands, files, comments): commands as token lists (shell quoting and
    backslash continuations resolved), here-documents `cat > F <<'EOF'` as
    files[F] = text, and the comment lines."""
    commands, files, comments = [], {}, []
    i, pending = 0, ""
    while i < len(lines):
        line = lines[i]
        i += 1
        if not pending and line.lstrip().startswith("#"):
            comments.append(line)
            continue
        if not pending and not line.strip():
            continue
        m = re.match(r"^cat > (\S+) <<'EOF'$", line)
        if m and not pending:
            body = []
            while lines[i] != "EOF":
                body.append(lines[i])
                i += 1
            i += 1
            files[m.group(1)] = "\n".join(body) + "\n"
            continue
        pending += line + "\n"
        if pending.rstrip().endswith("\\"):
            pending = pending.rstrip()[:-1] + " "
            continue
        try:
            tokens = shlex.split(pending)
        except ValueError:  # a quote spans lines
            continue
        commands.append(tokens)
        pending = ""
    if pending:
        raise AssertionError("unterminated command in the doc: " + pending)
    return commands, files, comments


# grpcurl's options (cmd/grpcurl/grpcurl.go): those taking a value, and flags.
GRPCURL_VALUED = {"d", "H", "cacert", "cert", "key", "max-time", "connect-timeout",
                  "keepalive-time", "authority", "servername", "import-path", "proto",
                  "protoset", "format", "rpc-header", "reflect-header", "max-msg-sz",
                  "user-agent", "protoset-out", "use-reflection"}
GRPCURL_FLAGS = {"plaintext", "insecure", "v", "vv", "emit-defaults", "msg-template",
                 "format-error", "allow-unknown-fields", "expand-headers", "help", "version"}


def parse_grpcurl(tokens):
    """Go flag parsing: options up to the first positional argument, then
    [address] (list|describe) [symbol] | address method. Returns a dict."""
    assert tokens[0] == "grpcurl"
    opts, args, stdin = {}, [], None
    i = 1
    while i < len(tokens) and tokens[i].startswith("-") and tokens[i] != "-":
        name = tokens[i].lstrip("-")
        value = None
        if "=" in name:
            name, value = name.split("=", 1)
        if name in GRPCURL_VALUED:
            if value is None:
                i += 1
                value = tokens[i]
            opts.setdefault(name, []).append(value)
        elif name in GRPCURL_FLAGS:
            opts[name] = [True]
        else:
            raise AssertionError("grpcurl has no option -%s: %s" % (name, " ".join(tokens)))
        i += 1
    rest = tokens[i:]
    if "<" in rest:
        k = rest.index("<")
        stdin = rest[k + 1]
        rest = rest[:k] + rest[k + 2:]
    for t in rest:
        if t.startswith("-"):
            raise AssertionError("grpcurl stops reading options at the first positional "
                                 "argument; %s comes too late: %s" % (t, " ".join(tokens)))
    if rest and rest[0] in ("list", "describe"):
        address, verb, symbol = None, rest[0], rest[1:]
    else:
        address, rest = rest[0], rest[1:]
        if rest and rest[0] in ("list", "describe"):
            verb, symbol = rest[0], rest[1:]
        else:
            verb, symbol = "invoke", rest
    if len(symbol) > 1 or (verb == "invoke" and len(symbol) != 1):
        raise AssertionError("wrong number of arguments: " + " ".join(tokens))
    return {"opts": opts, "address": address, "verb": verb,
            "symbol": symbol[0] if symbol else None, "stdin": stdin}


def split_json_documents(text):
    """Concatenated JSON values (grpcurl's and buf's request streams)."""
    decoder, docs, i = json.JSONDecoder(), [], 0
    while True:
        while i < len(text) and text[i].isspace():
            i += 1
        if i >= len(text):
            return docs
        doc, i = decoder.raw_decode(text, i)
        docs.append(doc)


# ---------------------------------------------------------------- reflection

class Reflection:
    """What grpcurl sees: the services and the file descriptors, from the server."""

    def __init__(self, channel):
        self.stub = reflection_pb2_grpc.ServerReflectionStub(channel)
        self.pool = descriptor_pool.DescriptorPool()
        self.files = set()
        reply = self._ask(reflection_pb2.ServerReflectionRequest(list_services=""))
        self.services = [s.name for s in reply.list_services_response.service]

    def _ask(self, request):
        replies = list(self.stub.ServerReflectionInfo(iter([request]), timeout=10))
        assert len(replies) == 1
        if replies[0].HasField("error_response"):
            raise KeyError(replies[0].error_response.error_message)
        return replies[0]

    def _add_files(self, serialized):
        protos = [descriptor_pb2.FileDescriptorProto.FromString(b) for b in serialized]
        by_name = {p.name: p for p in protos}

        def add(p):
            if p.name in self.files:
                return
            for dep in p.dependency:
                if dep not in self.files:
                    if dep in by_name:
                        add(by_name[dep])
                    else:
                        self._add_files(self._ask(reflection_pb2.ServerReflectionRequest(
                            file_by_filename=dep)).file_descriptor_response.file_descriptor_proto)
            self.pool.Add(p)
            self.files.add(p.name)
        for p in protos:
            add(p)

    def find(self, symbol):
        """Descriptor of a service, method (Svc.Method or Svc/Method), message or enum."""
        symbol = symbol.replace("/", ".")
        reply = self._ask(reflection_pb2.ServerReflectionRequest(file_containing_symbol=symbol))
        self._add_files(reply.file_descriptor_response.file_descriptor_proto)
        for lookup in (self.pool.FindServiceByName, self.pool.FindMessageTypeByName,
                       self.pool.FindEnumTypeByName, self.pool.FindMethodByName):
            try:
                return lookup(symbol)
            except KeyError:
                pass
        raise KeyError(symbol)

    def message_class(self, descriptor):
        return message_factory.MessageFactory(self.pool).GetPrototype(descriptor)


# ---------------------------------------------------------------- tests

class DocCommandsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(DOC) as f:
            cls.text = f.read()
        cls.server = testlib.TestServer(TEST_SERVER)
        cls.channel = grpc.insecure_channel(cls.server.address)
        cls.scratch = tempfile.mkdtemp(prefix="floorwatch-doc-")

    @classmethod
    def tearDownClass(cls):
        cls.channel.close()
        cls.server.stop()
        shutil.rmtree(cls.scratch, ignore_errors=True)

    def local(self, text):
        return text.replace(DOC_ADDRESS, self.server.address).replace(
            '"%s"' % DOC_SITE, '"%s"' % TEST_SITE)


class GrpcurlCommandsTest(DocCommandsTest):
    def setUp(self):
        self.commands, self.files, self.comments = parse_block(sh_block(self.text, "## grpcurl"))
        self.reflection = Reflection(self.channel)

    def test_block_has_the_documented_commands(self):
        self.assertEqual({c[0] for c in self.commands}, {"grpcurl"})
        parsed = [parse_grpcurl(c) for c in self.commands]
        verbs = [c["verb"] for c in parsed]
        self.assertIn("list", verbs)
        self.assertIn("describe", verbs)
        # Every RPC of the API is shown, and the health check.
        invoked = {c["symbol"] for c in parsed if c["verb"] == "invoke"}
        api = self.reflection.find("floorwatch.v1.FallDetector")
        self.assertEqual(invoked, {"floorwatch.v1.FallDetector/" + m.name for m in api.methods} |
                         {"grpc.health.v1.Health/Check"})
        self.assertEqual(set(self.files), {"frame.json", "patrol.json"})

    def test_the_readme_commands_are_checked_ones(self):
        # README.md shows a few of these commands: each must be a line of
        # the block checked here, so the README cannot drift from it.
        readme = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(DOC))), "README.md")
        with open(readme) as f:
            lines = [l.strip() for l in sh_block(f.read(), "## Debugging with grpcurl")
                     if l.strip().startswith("grpcurl ")]
        self.assertGreaterEqual(len(lines), 3)
        block = {l.strip() for l in sh_block(self.text, "## grpcurl")}
        for line in lines:
            self.assertIn(line, block)

    def test_every_name_in_the_block_resolves_through_reflection(self):
        names = set()
        for line in [" ".join(c) for c in self.commands] + self.comments:
            names.update(re.findall(r"\b((?:floorwatch|grpc)\.[A-Za-z0-9_.]+(?:/[A-Za-z]+)?)",
                                    line))
        self.assertIn("grpc.health.v1.Health/Check", names)
        for name in sorted(names):
            with self.subTest(name=name):
                self.reflection.find(name.rstrip("."))
        for service in ("floorwatch.v1.FallDetector", "grpc.health.v1.Health",
                        "grpc.reflection.v1alpha.ServerReflection"):
            self.assertIn(service, self.reflection.services)

    def test_each_command_is_well_formed_and_works(self):
        for tokens in self.commands:
            with self.subTest(command=" ".join(tokens)):
                self.check_command(parse_grpcurl(tokens))

    def check_command(self, cmd):
        self.assertIn("plaintext", cmd["opts"], "the test server (and the doc) use -plaintext")
        self.assertEqual(cmd["address"], DOC_ADDRESS)
        if cmd["verb"] == "list":
            if cmd["symbol"]:
                self.assertIn(cmd["symbol"], self.reflection.services)
                self.assertEqual(type(self.reflection.find(cmd["symbol"])).__name__,
                                 "ServiceDescriptor")
            return
        if cmd["verb"] == "describe":
            self.reflection.find(cmd["symbol"])
            return
        service, _, method_name = cmd["symbol"].replace("/", ".").rpartition(".")
        self.assertIn(service, self.reflection.services)
        method = self.reflection.find(service).methods_by_name[method_name]
        data = cmd["opts"].get("d", [None])[-1]
        if data == "@":
            self.assertIsNotNone(cmd["stdin"], "-d @ reads standard input: give it a < file")
            data = self.files[cmd["stdin"]]
        else:
            self.assertIsNone(cmd["stdin"], "only -d @ reads standard input")
        documents = split_json_documents(self.local(data)) if data else [{}]
        request_class = self.reflection.message_class(method.input_type)
        response_class = self.reflection.message_class(method.output_type)
        requests = [json_format.ParseDict(d, request_class()) for d in documents]
        if not method.client_streaming:
            self.assertEqual(len(requests), 1, "a unary request takes one JSON document")
        path = "/%s/%s" % (service, method_name)
        kwargs = dict(request_serializer=lambda m: m.SerializeToString(),
                      response_deserializer=response_class.FromString)
        if method.client_streaming and method.server_streaming:
            call = self.channel.stream_stream(path, **kwargs)
            responses = list(call(iter(requests), timeout=10))
            self.assertEqual(len(responses), len(requests), "one answer per message")
        elif method.server_streaming:  # WatchAlerts: follows until cancelled
            call = self.channel.unary_stream(path, **kwargs)
            stream = call(requests[0], timeout=1.5)
            with self.assertRaises(grpc.RpcError) as err:
                for _ in stream:
                    pass
            self.assertEqual(err.exception.code(), grpc.StatusCode.DEADLINE_EXCEEDED)
        elif method_name == "ResolveAlert":
            # The doc's example id is in no log of the test server: the
            # request reaches the handler, which names the id it did not find.
            call = self.channel.unary_unary(path, **kwargs)
            with self.assertRaises(grpc.RpcError) as err:
                call(requests[0], timeout=10)
            self.assertEqual(err.exception.code(), grpc.StatusCode.NOT_FOUND)
            self.assertIn(requests[0].alert_id, err.exception.details())
        else:
            call = self.channel.unary_unary(path, **kwargs)
            response = call(requests[0], timeout=10)
            self.assertIsInstance(response, response_class)
            if method_name == "Check":
                self.assertEqual(json_format.MessageToDict(response)["status"], "SERVING")
            if method_name == "DetectFrame":
                self.assertEqual(response.result.input_points, 4)


class BufCurlCommandsTest(DocCommandsTest):
    def test_each_buf_curl_command_runs(self):
        commands, _, _ = parse_block(sh_block(self.text, "### The same with buf curl (npm)", 1))
        grpcurl_files = parse_block(sh_block(self.text, "## grpcurl"))[1]
        for name, body in grpcurl_files.items():
            with open(os.path.join(self.scratch, name), "w") as f:
                f.write(self.local(body))
        buf = find_buf()
        self.assertEqual(len(commands), 8)
        for tokens in commands:
            self.assertEqual(tokens[:2], ["buf", "curl"])
            with self.subTest(command=" ".join(tokens)):
                argv = [buf] + [self.local(t) for t in tokens[1:]]
                run = subprocess.run(argv, cwd=self.scratch, capture_output=True, text=True,
                                     timeout=60)
                out = run.stdout
                if "WatchAlerts" in tokens[-1]:
                    # --timeout ends the stream: deadline exceeded (4 << 3).
                    self.assertEqual(run.returncode, 4 << 3, run.stderr)
                    continue
                self.assertEqual(run.returncode, 0, run.stderr)
                if "--list-services" in tokens:
                    self.assertIn("floorwatch.v1.FallDetector", out.split())
                elif "--list-methods" in tokens:
                    self.assertIn("floorwatch.v1.FallDetector/Patrol", out.split())
                    self.assertIn("grpc.health.v1.Health/Check", out.split())
                else:
                    answers = split_json_documents(out)
                    self.assertGreaterEqual(len(answers), 1, out)
                    if tokens[-1].endswith("/Check"):
                        self.assertEqual(answers[0]["status"], "SERVING")
                    if tokens[-1].endswith("/Patrol"):
                        self.assertEqual(len(answers), 3)
                        self.assertIn("started", answers[0])
                        self.assertIn("frame", answers[2])
                    if tokens[-1].endswith("/DetectFrame"):
                        self.assertEqual(answers[0]["result"]["inputPoints"], "4")
                    if tokens[-1].endswith("/GetServerInfo"):
                        self.assertEqual(answers[0]["sites"][0]["siteId"], TEST_SITE)


if __name__ == "__main__":
    case = GrpcurlCommandsTest if MODE == "grpcurl" else BufCurlCommandsTest
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(case)
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if result.wasSuccessful() else 1)
