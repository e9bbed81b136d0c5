"""Shared by the Python service tests: stubs generated from proto/ with
Debian's grpc_tools, and floorwatch-test-server started on a free loopback
port (fake detector, site "home"; tests/server/test_server_main.cc)."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def generate_stubs(proto_dir, out_dir):
    """Writes the detector and reflection stubs into out_dir and puts it on sys.path."""
    from grpc_tools import protoc
    import grpc_tools
    include = os.path.join(os.path.dirname(grpc_tools.__file__), "_proto")
    os.makedirs(out_dir, exist_ok=True)
    for root, name in ((proto_dir, "floorwatch/v1/detector.proto"),
                       (os.path.join(HERE, "protos"), "grpc_reflection_v1alpha/reflection.proto")):
        args = ["protoc", "-I", root, "-I", include, "--python_out=" + out_dir,
                "--grpc_python_out=" + out_dir, os.path.join(root, name)]
        if protoc.main(args) != 0:
            raise RuntimeError("protoc failed for " + name)
    sys.path.insert(0, out_dir)


class TestServer:
    """floorwatch-test-server in a temporary folder; port once it serves."""

    def __init__(self, binary):
        self.dir = tempfile.mkdtemp(prefix="floorwatch-py-")
        self.proc = subprocess.Popen([binary, self.dir])
        port_file = os.path.join(self.dir, "port")
        self.port = 0
        for _ in range(500):
            if os.path.exists(port_file):
                with open(port_file) as f:
                    text = f.read().strip()
                if text:
                    self.port = int(text)
                    break
            time.sleep(0.02)
        if not self.port:
            self.stop()
            raise RuntimeError("test server did not start")

    @property
    def address(self):
        return "127.0.0.1:%d" % self.port

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            self.proc.wait(timeout=20)
        shutil.rmtree(self.dir, ignore_errors=True)
