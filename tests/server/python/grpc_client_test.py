#!/usr/bin/python3
"""A client outside C++: Debian's python3-grpcio calling floorwatch-test-server.

Usage (ctest runs it): grpc_client_test.py TEST_SERVER PROTO_DIR OUT_DIR

Generates the Python stubs from proto/ (and the reflection proto beside
this file) into OUT_DIR with grpc_tools.protoc, starts the server on a free
loopback port, and checks DetectFrame, Patrol, WatchAlerts, ListAlerts,
ResolveAlert, GetServerInfo and server reflection.
"""
import os
import struct
import sys
import unittest

TEST_SERVER, PROTO_DIR, OUT_DIR = sys.argv[1:4]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import testlib  # noqa: E402

testlib.generate_stubs(PROTO_DIR, OUT_DIR)
import grpc  # noqa: E402
from floorwatch.v1 import detector_pb2 as pb  # noqa: E402
from floorwatch.v1 import detector_pb2_grpc as pb_grpc  # noqa: E402
from grpc_reflection_v1alpha import reflection_pb2, reflection_pb2_grpc  # noqa: E402

W, H = 32, 24  # the test server's camera (tests/server/server_test_util.h)


def intrinsics():
    return pb.CameraIntrinsics(width=W, height=H, fx=20.0, fy=20.0, cx=16.0, cy=12.0)


def pose():
    # Camera at (0, 1, 0.5) looking along map +x: R = [[0,0,1],[-1,0,0],[0,-1,0]].
    return pb.Pose(translation=pb.Vector3(x=0.0, y=1.0, z=0.5),
                   rotation=pb.Quaternion(x=-0.5, y=0.5, z=-0.5, w=0.5))


def depth_bytes(centre_mm, background_mm=2000):
    values = [background_mm] * (W * H)
    values[(H // 2) * W + W // 2] = centre_mm
    return struct.pack("<%dH" % len(values), *values)


def frame(t, centre_mm):
    return pb.Frame(timestamp_s=t, pose=pose(), depth=pb.DepthImage16(data=depth_bytes(centre_mm)))


class GrpcClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = testlib.TestServer(TEST_SERVER)
        cls.channel = grpc.insecure_channel(cls.server.address)
        cls.stub = pb_grpc.FallDetectorStub(cls.channel)

    @classmethod
    def tearDownClass(cls):
        cls.channel.close()
        cls.server.stop()

    def test_detect_frame(self):
        reply = self.stub.DetectFrame(pb.DetectFrameRequest(
            intrinsics=intrinsics(), frame=frame(1.0, 2000), site_id="home"), timeout=10)
        self.assertEqual(reply.detector, "fake")
        self.assertEqual(len(reply.result.kept), 1)
        self.assertAlmostEqual(reply.result.kept[0].centroid.x, 2.0, places=5)
        rejected = self.stub.DetectFrame(pb.DetectFrameRequest(
            intrinsics=intrinsics(), frame=frame(1.0, 4500), site_id="home"), timeout=10)
        self.assertEqual(len(rejected.result.kept), 0)
        self.assertEqual(len(rejected.result.map_rejected), 1)

    def test_bad_input_gets_invalid_argument(self):
        bad = frame(1.0, 2000)
        bad.depth.data = bad.depth.data[:-3]
        with self.assertRaises(grpc.RpcError) as err:
            self.stub.DetectFrame(pb.DetectFrameRequest(intrinsics=intrinsics(), frame=bad),
                                  timeout=10)
        self.assertEqual(err.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)

    def test_patrol_then_watch_alerts(self):
        def requests():
            yield pb.PatrolRequest(start=pb.SessionStart(
                robot_id="py-robot", site_id="home", intrinsics=intrinsics(), depth_scale=0.001))
            for i in range(25):
                yield pb.PatrolRequest(frame=frame(500.0 + 0.1 * i, 2500))
        responses = list(self.stub.Patrol(requests(), timeout=30))
        self.assertTrue(responses[0].HasField("started"))
        self.assertEqual(len(responses), 26)
        alerts = [a for r in responses[1:] for a in r.frame.alerts]
        self.assertTrue(any(a.type == pb.AlertEvent.CONFIRMED for a in alerts))
        self.assertEqual(len(responses[-1].frame.people), 1)
        self.assertAlmostEqual(responses[-1].frame.people[0].position.x, 2.5, places=5)

        stream = self.stub.WatchAlerts(pb.WatchAlertsRequest(after_sequence=0), timeout=10)
        got = []
        for event in stream:
            got.append(event)
            if len(got) == len(alerts):
                break
        stream.cancel()
        self.assertEqual([e.event_id for e in got], [a.event_id for a in alerts])
        self.assertEqual(sorted(e.sequence for e in got), [e.sequence for e in got])

        listed = self.stub.ListAlerts(pb.ListAlertsRequest(), timeout=10)
        self.assertIn(alerts[0].alert_id, [a.alert_id for a in listed.alerts])
        info = self.stub.GetServerInfo(pb.GetServerInfoRequest(), timeout=10)
        self.assertGreaterEqual(info.counters.sessions_created, 1)

        # A backend resolves the alert; it leaves the active list.
        resolved = self.stub.ResolveAlert(pb.ResolveAlertRequest(
            alert_id=alerts[0].alert_id, resolved_by="py-backend"), timeout=10)
        self.assertFalse(resolved.alert.active)
        self.assertEqual(resolved.alert.resolved_by, "py-backend")
        self.assertEqual(resolved.event.type, pb.AlertEvent.CLEARED)
        active = self.stub.ListAlerts(pb.ListAlertsRequest(only_active=True), timeout=10)
        self.assertNotIn(alerts[0].alert_id, [a.alert_id for a in active.alerts])
        with self.assertRaises(grpc.RpcError) as err:
            self.stub.ResolveAlert(pb.ResolveAlertRequest(alert_id="home/0/1", resolved_by="py"),
                                   timeout=10)
        self.assertEqual(err.exception.code(), grpc.StatusCode.NOT_FOUND)

    def test_a_malformed_patrol_message_is_invalid_argument(self):
        # Bytes that are not a PatrolRequest after a good start and frame,
        # and a start whose robot_id is not UTF-8: each ends the stream with
        # INVALID_ARGUMENT (once the end of the stream and OK), and the
        # frames before it were answered.
        patrol = self.channel.stream_stream(
            "/floorwatch.v1.FallDetector/Patrol",
            request_serializer=lambda b: b, response_deserializer=pb.PatrolResponse.FromString)
        start = pb.PatrolRequest(start=pb.SessionStart(
            robot_id="py-garbage", site_id="home", intrinsics=intrinsics())).SerializeToString()
        # No return at the centre: no detection, and an early timestamp, so
        # the site's clock stays behind the other tests' patrols.
        good = pb.PatrolRequest(frame=frame(1.0, 0)).SerializeToString()
        garbage = b"\x12\xff\xff\xff\xff\x0f\x01"
        not_utf8 = bytearray(pb.PatrolRequest(start=pb.SessionStart(
            robot_id="py-zz", site_id="home", intrinsics=intrinsics())).SerializeToString())
        not_utf8[not_utf8.index(b"py-zz") + 3] = 0xff
        for messages, answered in (([start, good, garbage, good], 2), ([bytes(not_utf8)], 0)):
            call = patrol(iter(messages), timeout=10)
            got = []
            with self.assertRaises(grpc.RpcError) as err:
                for r in call:
                    got.append(r)
            self.assertEqual(err.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
            self.assertIn("could not be parsed", err.exception.details())
            self.assertEqual(len(got), answered)

    def test_reflection_lists_the_service(self):
        stub = reflection_pb2_grpc.ServerReflectionStub(self.channel)
        replies = list(stub.ServerReflectionInfo(
            iter([reflection_pb2.ServerReflectionRequest(list_services="")]), timeout=10))
        names = [s.name for s in replies[0].list_services_response.service]
        self.assertIn("floorwatch.v1.FallDetector", names)
        self.assertIn("grpc.health.v1.Health", names)
        files = list(stub.ServerReflectionInfo(iter([reflection_pb2.ServerReflectionRequest(
            file_containing_symbol="floorwatch.v1.FallDetector")]), timeout=10))
        self.assertTrue(files[0].file_descriptor_response.file_descriptor_proto)
        # The health service is described too (server/proto/grpc/health/v1).
        health = list(stub.ServerReflectionInfo(iter([reflection_pb2.ServerReflectionRequest(
            file_containing_symbol="grpc.health.v1.Health")]), timeout=10))
        self.assertFalse(health[0].HasField("error_response"))
        self.assertTrue(health[0].file_descriptor_response.file_descriptor_proto)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
