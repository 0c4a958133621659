#!/usr/bin/python3
"""pynmea2 (Debian python3-nmea2) parses every sentence `gyrocompass run` sends.

Two runs with every sentence configured (nmea.sentences hdt, ths, phtro, pgyro) send UDP to this
script: a recording (THS mode A once ALIGNED) with talker IN, and the simulator (mode S) with the
default talker HE. Each datagram must parse with pynmea2.parse(check=True) (framing, checksum,
talker, fields); the values are then checked: heading within 3 sigma of the simulated truth, mode
V before and A/S after ALIGNED, pitch and roll letters. pynmea2 1.15 has no THS class: the script
registers one the way pynmea2 defines its own (a TalkerSentence subclass with the IEC 61162-1
fields), so framing and checksum are still pynmea2's. Exit 77 (skip) only when pynmea2 is not
installed. Usage: pynmea2_test.py GYROCOMPASS_BINARY CYCLONEDDS_XML DDS_DOMAIN
"""
import os
import socket
import subprocess
import sys
import tempfile
import time

try:
    import pynmea2
except ImportError as e:
    print("SKIP: pynmea2 not importable by %s (Debian package python3-nmea2): %s"
          % (sys.executable, e))
    sys.exit(77)

TRUTH_DEG = 123.4

if not hasattr(pynmea2.types.talker, "THS"):
    class THS(pynmea2.TalkerSentence):
        """True heading and status (IEC 61162-1 ed. 4): heading [deg], mode A/E/M/S/V."""
        fields = (("Heading", "heading", float), ("Mode indicator", "mode"))


def fail(text):
    print("FAIL: " + text, file=sys.stderr)
    sys.exit(1)


def run(exe, domain, source, talker, extra_env):
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", 0))
    rx.settimeout(0.2)
    port = rx.getsockname()[1]
    args = [exe, "run", "--source", source, "--domain", str(domain), "--lat", "49",
            "--window", "10", "--sensor-id", "pynmea2-%d-%s" % (os.getpid(), talker),
            "--set", "noise.gyro_arw_deg_sqrt_h=0.003", "--set", "nmea.enabled=true",
            "--set", "nmea.destination=udp://127.0.0.1:%d" % port, "--set", "nmea.rate_hz=2",
            "--set", "nmea.sentences=hdt,ths,phtro,pgyro"]
    if talker != "HE":
        args += ["--set", "nmea.talker=" + talker]
    child = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             env=extra_env)
    datagrams = []
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        try:
            datagrams.append(rx.recv(4096).decode("ascii"))
        except socket.timeout:
            if child.poll() is not None:
                break
    try:
        err = child.communicate(timeout=10)[1].decode(errors="replace")
    except subprocess.TimeoutExpired:
        child.kill()
        fail("gyrocompass run still running after 120 s")
    if child.returncode != 0:
        fail("gyrocompass run exit %d: %s" % (child.returncode, err[-2000:]))
    return datagrams


def check(datagrams, talker, aligned_mode):
    if len(datagrams) < 40:
        fail("only %d datagrams" % len(datagrams))
    kinds = {}
    aligned = False
    sigma = None
    headings = []
    for d in datagrams:
        if not d.endswith("\r\n"):
            fail("not terminated by CR LF: %r" % d)
        try:
            msg = pynmea2.parse(d.strip(), check=True)
        except pynmea2.ParseError as e:
            fail("pynmea2 cannot parse %r: %s" % (d, e))
        if isinstance(msg, pynmea2.ProprietarySentence):
            name = "P" + msg.manufacturer + msg.data[0]
        else:
            if msg.talker != talker:
                fail("talker %s, expected %s: %r" % (msg.talker, talker, d))
            name = msg.sentence_type
        kinds[name] = kinds.get(name, 0) + 1
        if name == "PGYRO":
            aligned = msg.data[1] == "ALIGNED"
            if aligned:
                sigma = float(msg.data[3])
        elif name == "HDT":
            if msg.heading is not None:
                headings.append(float(msg.heading))
            if msg.hdg_true != "T":
                fail("HDT without T: %r" % d)
        elif name == "THS":
            if msg.mode not in ("A", "S", "V"):
                fail("THS mode %r: %r" % (msg.mode, d))
            if msg.heading is None and msg.mode != "V":
                fail("THS without a heading but mode %s: %r" % (msg.mode, d))
            if msg.heading is not None:
                if msg.mode != aligned_mode:
                    fail("THS with a heading, mode %s, expected %s: %r" % (msg.mode, aligned_mode, d))
                headings.append(float(msg.heading))
        elif name == "PHTRO":
            if msg.data[1] and (msg.data[2] not in ("M", "P") or msg.data[4] not in ("B", "T")):
                fail("PHTRO letters: %r" % d)
    for name in ("HDT", "THS", "PHTRO", "PGYRO"):
        if kinds.get(name, 0) == 0:
            fail("no %s among %s" % (name, kinds))
    if sigma is None or not headings:
        fail("never ALIGNED with a heading: %s" % kinds)
    worst = max(abs((h - TRUTH_DEG + 180.0) % 360.0 - 180.0) for h in headings)
    if worst > 3.0 * sigma:
        fail("heading %.3f deg off the truth, more than 3 sigma (%.3f)" % (worst, sigma))
    print("talker %s: %d sentences parsed by pynmea2 %s %s; worst heading error %.3f deg, "
          "sigma %.3f" % (talker, len(datagrams), pynmea2.version, kinds, worst, sigma))


def main():
    exe, xml, domain = sys.argv[1], sys.argv[2], int(sys.argv[3])
    env = dict(os.environ, CYCLONEDDS_URI="file://" + xml)
    with tempfile.TemporaryDirectory() as work:
        rec = os.path.join(work, "static.kvh")
        r = subprocess.run([exe, "simulate", "--out", rec, "--heading", str(TRUTH_DEG),
                            "--lat", "49", "--seed", "7", "--arw", "0.003", "--duration", "25"],
                           capture_output=True, env=env)
        if r.returncode != 0:
            fail("simulate: " + r.stderr.decode(errors="replace"))
        check(run(exe, domain, "file://%s?speed=10" % rec, "IN", env), "IN", "A")
    sim = "sim://?heading=%s&arw=0.003&seed=7&duration=25&speed=10" % TRUTH_DEG
    check(run(exe, domain + 1, sim, "HE", env), "HE", "S")
    print("PASS")


if __name__ == "__main__":
    main()
