#!/usr/bin/python3
"""docs/ros.md matches the code: the parameter tables are exactly what emonav_ros_params prints, and the
topic tables list exactly the topics each node advertises and subscribes (read from its source).

usage: check_docs.py EMONAV_ROS_PARAMS DOCS_ROS_MD
"""
import os
import re
import subprocess
import sys

SOURCES = {"emonav_navigator": "navigator_node.cpp", "emonav_sim": "sim_node.cpp"}
CALL = re.compile(r'(nh_|pnh_)\.(advertise<([\w:]+)>|subscribe)\("([^"]+)"')


def section(text, marker):
    m = re.search(r"<!-- %s -->\n(.*?)<!-- end -->" % re.escape(marker), text, re.S)
    if not m:
        sys.exit("docs: no section <!-- %s --> ... <!-- end -->" % marker)
    return m.group(1)


def code_topics(source):
    topics = set()
    for handle, call, _, name in CALL.findall(open(source).read()):
        name = ("~" + name) if handle == "pnh_" else name
        topics.add((name, "publishes" if call.startswith("advertise") else "subscribes"))
    return topics


def doc_topics(table):
    rows = re.findall(r"^\| `([^`]+)` \| (publishes|subscribes) \|", table, re.M)
    return set(rows)


def main():
    params_tool, docs = sys.argv[1], sys.argv[2]
    text = open(docs).read()
    bad = []
    for node in ("navigator", "sim"):
        want = subprocess.run([params_tool, node], check=True, stdout=subprocess.PIPE, text=True).stdout
        if section(text, "parameters emonav_%s" % node) != want:
            bad.append("the parameter table of emonav_%s differs from `emonav_ros_params %s`:\n%s" % (node, node, want))
    src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src")
    for node, file in SOURCES.items():
        code = code_topics(os.path.join(src, file))
        doc = doc_topics(section(text, "topics %s" % node))
        if code != doc:
            bad.append("topics of %s: in the code only %s; in the docs only %s"
                       % (node, sorted(code - doc), sorted(doc - code)))
    for b in bad:
        print(b, file=sys.stderr)
    print("docs/ros.md: %s" % ("differs from the code" if bad else "parameters and topics match the code"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
