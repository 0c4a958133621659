#!/usr/bin/env python3
"""Lists every test that ctest did not run (skipped or disabled) with its reason, from ctest's
JUnit report (ctest --output-junit), and fails when one is not on the allow-list.

Usage: ctest-skips.py JUNIT.xml ALLOWLIST [--report-only]
Exit:  0 every skip allowed (or --report-only), 1 a skip not on the allow-list, 2 bad input.
"""
import re
import sys
import xml.etree.ElementTree as ET


def reason_of(case):
    out = case.findtext("system-out") or ""
    # GoogleTest: "file:line: Skipped\n<message>\n[  SKIPPED ] Suite.Name"
    m = re.search(r": Skipped\n(.*?)\n\[  SKIPPED \]", out, re.S)
    if m and m.group(1).strip():
        return " ".join(m.group(1).split())
    for line in out.splitlines():
        if re.search(r"\bSKIP(PED)?\b:", line):
            return line.strip()
    skipped = case.find("skipped")
    if skipped is not None and skipped.get("message"):
        return "(no reason printed; ctest: %s)" % skipped.get("message")
    return "(no reason printed; ctest status %s)" % case.get("status")


def load_allowlist(path):
    entries = []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = line.split(None, 1)
            if len(parts) != 2:
                sys.exit("%s:%d: need 'NAME-REGEX REASON-REGEX'" % (path, n))
            entries.append((re.compile(parts[0]), re.compile(parts[1]), n))
    return entries


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    report_only = "--report-only" in argv[3:]
    try:
        root = ET.parse(argv[1]).getroot()
    except (OSError, ET.ParseError) as e:
        print("skips: cannot read the ctest report %s: %s" % (argv[1], e), file=sys.stderr)
        return 2
    allow = load_allowlist(argv[2])
    cases = root.iter("testcase")
    total = 0
    skipped = []
    for case in cases:
        total += 1
        if case.get("status") in ("notrun", "disabled"):
            skipped.append((case.get("name"), reason_of(case)))
    bad = 0
    for name, reason in skipped:
        hit = next((n for name_re, reason_re, n in allow
                    if name_re.fullmatch(name) and reason_re.search(reason)), None)
        if hit is None:
            bad += 1
            print("skips: SKIPPED, NOT ALLOWED: %s: %s" % (name, reason))
        else:
            print("skips: skipped (allowed, %s:%d): %s: %s" % (argv[2], hit, name, reason))
    print("skips: %d of %d tests skipped, %d not on the allow-list" % (len(skipped), total, bad))
    if total == 0:
        print("skips: the ctest report lists no test", file=sys.stderr)
        return 1
    return 0 if (bad == 0 or report_only) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
