#!/usr/bin/python3
"""Runs one rostest against a master of its own: a free port on 127.0.0.1, `rosmaster --core` there, the
rostest with --reuse-master, a bound on the time, and every process it started ended (their process
groups), whatever happens. Exit code: the rostest's (124 on the time bound).

usage: run_rostest.py --devel DEVEL_DIR --timeout SECONDS TEST_FILE [arg:=value ...]
"""
import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import uuid
import xmlrpc.client
import xml.etree.ElementTree as ET


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def devel_environment(devel):
    """The environment of `source DEVEL/setup.sh`, as a dict."""
    out = subprocess.run(["bash", "-c", 'source "$0/setup.sh" && env -0', devel],
                         check=True, stdout=subprocess.PIPE).stdout
    env = {}
    for item in out.split(b"\0"):
        if b"=" in item:
            key, value = item.split(b"=", 1)
            env[key.decode()] = value.decode()
    return env


def descendants(pid):
    """Every live descendant of `pid` (roslaunch starts each node in a session of its own)."""
    children = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open("/proc/%s/stat" % entry) as f:
                    ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(entry))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def end_tree(proc, grace=5.0):
    """SIGINT to the process and its group (roslaunch then ends its nodes), SIGKILL to whatever of the
    process, its group and its descendants is left after `grace` seconds."""
    if proc is None:
        return
    tree = descendants(proc.pid)
    try:
        os.killpg(proc.pid, signal.SIGINT)
    except ProcessLookupError:
        pass
    try:
        proc.wait(timeout=grace)
    except subprocess.TimeoutExpired:
        pass
    for pid in [proc.pid] + tree + descendants(proc.pid):
        try:
            os.kill(pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def failures_in(results):
    """Names of the failed or erroneous tests in the JUnit XML files under `results` (and a note when
    there are none at all: a rostest that ran nothing has not passed)."""
    failed, cases = [], 0
    for root, _, files in os.walk(results):
        for name in files:
            if name.endswith(".xml"):
                tree = ET.parse(os.path.join(root, name))
                for out in tree.iter("system-out"):
                    if out.text and out.text.strip():
                        print(out.text.strip(), flush=True)
                for case in tree.iter("testcase"):
                    cases += 1
                    if case.find("failure") is not None or case.find("error") is not None:
                        failed.append(case.get("name", name))
    return failed if cases else ["no test result"]


def wait_for_master(uri, deadline):
    master = xmlrpc.client.ServerProxy(uri)
    while time.monotonic() < deadline:
        try:
            code, _, _ = master.getPid("/run_rostest")
            if code == 1:
                return True
        except OSError:
            pass
        time.sleep(0.1)
    return False


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--devel", required=True)
    parser.add_argument("--timeout", type=float, required=True)
    parser.add_argument("test_file")
    parser.add_argument("args", nargs="*")
    a = parser.parse_args()

    env = devel_environment(a.devel)
    port = free_port()
    home = tempfile.mkdtemp(prefix="emonav_rostest_")
    env.update({"ROS_MASTER_URI": "http://127.0.0.1:%d" % port, "ROS_IP": "127.0.0.1", "ROS_HOME": home,
                "ROS_LOG_DIR": os.path.join(home, "log"), "PYTHONUNBUFFERED": "1"})
    env.pop("ROS_HOSTNAME", None)
    deadline = time.monotonic() + a.timeout
    master = test = None
    try:
        master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env, start_new_session=True,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        if not wait_for_master(env["ROS_MASTER_URI"], min(deadline, time.monotonic() + 20.0)):
            print("run_rostest: the master on port %d did not start" % port, file=sys.stderr)
            return 1
        # roscore sets /run_id (roslaunch and rostest read it); a bare `rosmaster --core` does not.
        xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"]).setParam("/run_rostest", "/run_id", str(uuid.uuid4()))
        print("run_rostest: master on %s" % env["ROS_MASTER_URI"], flush=True)
        results = os.path.join(home, "results")
        test = subprocess.Popen(["rostest", "--reuse-master", "--results-base-dir", results, a.test_file] + a.args,
                                env=env, start_new_session=True)
        try:
            code = test.wait(timeout=max(1.0, deadline - time.monotonic()))
            failed = failures_in(results)
            if failed:
                print("run_rostest: failed: %s (logs in %s)" % (", ".join(failed), home), file=sys.stderr)
            elif code == 0:
                shutil.rmtree(home, ignore_errors=True)
            return code or (1 if failed else 0)
        except subprocess.TimeoutExpired:
            print("run_rostest: %s did not finish within %.0f s" % (a.test_file, a.timeout), file=sys.stderr)
            return 124
    finally:
        end_tree(test)
        end_tree(master)


if __name__ == "__main__":
    sys.exit(main())
