#!/usr/bin/env python3
"""The render farm, for real: a private single-node Slurm on 127.0.0.1 exports a shot.

The test
  1. makes a temp dir and, in it, a MUNGE key, a munged on its own socket, a slurm.conf
     (own ports picked free in 16800-16900, state, spool, pid and log files in the temp dir,
     auth/munge through that socket, no accounting, no cgroups), a slurmctld and a slurmd
     (both in the foreground, -D, started here);
  2. waits (bounded) until sinfo shows the node idle;
  3. makes a small project with `underglass-cli new --fill` (8 frames) and exports it locally;
  4. submits packaging/farm/underglass-slurm-export.sh, per format, as a 4-task array job
     (`sbatch --wait --array=0-3`, bounded) that exports the same shot in 4 chunks, and beside
     it a job that must fail (frames past the shot's end), whose exit status 1 must come back
     through `sbatch --wait`;
  5. checks that the farm wrote exactly the local export's files, each equal byte for byte
     (cmp), and that the 4 tasks each took a contiguous part;
  6. always (also on failure, SIGTERM or SIGINT) cancels its job and stops slurmd, slurmctld
     and munged by the PIDs it started -- never by name -- and removes the temp dir
     (UG_FARM_KEEP=1 keeps it, for a post-mortem).

Assumptions: it runs as root (CI does: slurmd must run jobs as the submitting user and
SlurmUser=root keeps every daemon in one uid); not root fails at once with a message. The
Debian packages slurmctld, slurmd, slurm-client and munge are installed (scripts/packages.txt);
any system munged/slurmd a package postinst may have started is left alone: this test uses
its own socket, ports and config and talks to nothing else. Nothing listens beyond 127.0.0.1
(CommunicationParameters=NoCtldInAddrAny,NoInAddrAny). If the test process is killed outright
(SIGKILL), the daemons get SIGTERM from the kernel (PR_SET_PDEATHSIG); only its temp dir
(/tmp/ug-farm-*) is left behind then. Typical run: 15-40 s.

Formats: EXR and PNG by default (--formats exr,png,tiff,dpx for more). Each is exported
locally to out-FMT/, moved aside, and exported on the farm to the same out-FMT/ paths, because
DPX headers carry the file name they were written under.

Usage: slurm_export_test.py --cli PATH/underglass-cli --script PATH/underglass-slurm-export.sh [--formats exr,png]
"""

import argparse
import ctypes
import json
import os
import random
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

CHUNKS = 4
FRAMES = 8
START_TIMEOUT_S = 45   # daemons up and the node idle
JOB_TIMEOUT_S = 120    # the whole array job
STOP_TIMEOUT_S = 15    # each daemon, after SIGTERM, before SIGKILL


class Failure(Exception):
    pass


def log(msg):
    print("farm: " + msg, flush=True)


def tail(path, lines=25):
    try:
        with open(path, errors="replace") as f:
            text = f.read().splitlines()
    except OSError as e:
        return "  (%s: %s)" % (path, e.strerror)
    return "\n".join("  | " + l for l in text[-lines:]) or "  (empty)"


_libc = ctypes.CDLL(None, use_errno=True)


def _die_with_parent():
    # PR_SET_PDEATHSIG = 1: if this test is SIGKILLed, its daemons get SIGTERM.
    _libc.prctl(1, signal.SIGTERM, 0, 0, 0)


class Farm:
    def __init__(self, cli, script):
        self.cli = cli
        self.script = script
        self.tmp = tempfile.mkdtemp(prefix="ug-farm-")
        # munged wants every directory above its socket searchable by all, none writable by others.
        os.chmod(self.tmp, 0o711)
        self.daemons = []  # (name, Popen, log path), in start order
        self.clients = []  # sbatch --wait processes started here
        self.env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
        self.conf = self.path("slurm.conf")
        self.env["SLURM_CONF"] = self.conf
        self.munge_socket = self.path("munge", "munge.socket")
        self.logs = []

    def path(self, *parts):
        return os.path.join(self.tmp, *parts)

    def run(self, cmd, timeout=60, check=True, **kw):
        try:
            r = subprocess.run(cmd, env=self.env, capture_output=True, text=True, timeout=timeout, **kw)
        except subprocess.TimeoutExpired:
            raise Failure("%s did not finish in %d s" % (" ".join(cmd), timeout))
        if check and r.returncode != 0:
            raise Failure("%s failed (exit %d):\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
        return r

    def start(self, name, cmd, logfile):
        out = open(logfile, "ab")
        p = subprocess.Popen(cmd, env=self.env, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                             preexec_fn=_die_with_parent, cwd=self.tmp)
        out.close()
        self.daemons.append((name, p, logfile))
        self.logs.append(logfile)
        log("started %s, pid %d" % (name, p.pid))
        return p

    def check_alive(self):
        for name, p, logfile in self.daemons:
            if p.poll() is not None:
                raise Failure("%s (pid %d) exited with status %d; its log:\n%s" % (name, p.pid, p.returncode, tail(logfile)))

    def logs_tails(self):
        return "\n".join("%s:\n%s" % (os.path.basename(l), tail(l)) for l in dict.fromkeys(self.logs))

    # --- MUNGE ------------------------------------------------------------------------------
    def start_munge(self):
        os.mkdir(self.path("munge"), 0o755)
        key = self.path("munge", "munge.key")
        if shutil.which("mungekey"):
            self.run(["mungekey", "--create", "--bits=1024", "--keyfile=" + key])
        else:
            with open(key, "wb") as f:
                f.write(os.urandom(128))
        os.chmod(key, 0o400)
        logfile = self.path("munged.log")
        self.start("munged", ["munged", "--foreground", "--socket=" + self.munge_socket, "--key-file=" + key,
                              "--pid-file=" + self.path("munge", "munged.pid"),
                              "--seed-file=" + self.path("munge", "munged.seed"),
                              "--log-file=" + logfile, "--num-threads=2"], logfile)
        deadline = time.monotonic() + 15
        while True:
            self.check_alive()
            if os.path.exists(self.munge_socket):
                cred = self.run(["munge", "--socket=" + self.munge_socket, "--no-input"], check=False)
                if cred.returncode == 0:
                    self.run(["unmunge", "--socket=" + self.munge_socket], input=cred.stdout)
                    return
            if time.monotonic() > deadline:
                raise Failure("munged did not answer on %s within 15 s:\n%s" % (self.munge_socket, tail(logfile)))
            time.sleep(0.1)

    # --- Slurm ------------------------------------------------------------------------------
    @staticmethod
    def free_ports(n):
        """n TCP ports in 16800-16900 free on 127.0.0.1 now (random order: parallel runs differ)."""
        candidates = list(range(16800, 16901))
        random.shuffle(candidates)
        ports = []
        for port in candidates:
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            try:
                s.bind(("127.0.0.1", port))
                ports.append(port)
            except OSError:
                pass
            finally:
                s.close()
            if len(ports) == n:
                return ports
        raise Failure("no %d free TCP ports in 16800-16900 on 127.0.0.1" % n)

    def hardware(self):
        """The node line slurmd itself reports (slurmd -C), so the config matches the hardware."""
        env = dict(self.env)
        env.pop("SLURM_CONF", None)
        hw = {}
        try:
            r = subprocess.run(["slurmd", "-C"], env=env, capture_output=True, text=True, timeout=30)
            for key in ("CPUs", "Boards", "SocketsPerBoard", "CoresPerSocket", "ThreadsPerCore", "RealMemory"):
                m = re.search(r"\b%s=(\d+)" % key, r.stdout)
                if m:
                    hw[key] = int(m.group(1))
        except (OSError, subprocess.TimeoutExpired):
            pass
        if "CPUs" not in hw or "RealMemory" not in hw:  # fall back on a flat description
            hw = {"CPUs": os.cpu_count() or 1}
            with open("/proc/meminfo") as f:
                hw["RealMemory"] = int(re.search(r"MemTotal:\s+(\d+)", f.read()).group(1)) // 1024
        return hw

    def write_conf(self):
        ctld_port, slurmd_port = self.free_ports(2)
        hw = self.hardware()
        for d in ("state", "spool"):
            os.mkdir(self.path(d), 0o755)
        node = " ".join("%s=%d" % kv for kv in hw.items())
        conf = f"""# Written by tests/farm/slurm_export_test.py: a private single-node cluster on 127.0.0.1.
ClusterName=ugfarmtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.munge_socket}
StateSaveLocation={self.path("state")}
SlurmdSpoolDir={self.path("spool")}
SlurmctldPidFile={self.path("slurmctld.pid")}
SlurmdPidFile={self.path("slurmd.pid")}
SlurmctldLogFile={self.path("slurmctld.log")}
SlurmdLogFile={self.path("slurmd.log")}
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
# sbatch --wait polls every 2 s while 2 >= MinJobAge/2; a larger MinJobAge lets its sleep grow
# to 32 s, which would make this test wait ~30 s for jobs that finished long before.
MinJobAge=4
MailProg=/bin/true
NodeName=localhost NodeAddr=127.0.0.1 {node} State=UNKNOWN
PartitionName=ugfarm Nodes=localhost Default=YES MaxTime=INFINITE State=UP
"""
        with open(self.conf, "w") as f:
            f.write(conf)
        log("slurm.conf: ports %d (slurmctld) %d (slurmd), node %s" % (ctld_port, slurmd_port, node))

    def start_slurm(self):
        self.write_conf()
        self.logs += [self.path("slurmctld.log"), self.path("slurmd.log")]
        self.start("slurmctld", ["slurmctld", "-D", "-f", self.conf], self.path("slurmctld.out"))
        self.start("slurmd", ["slurmd", "-D", "-f", self.conf, "-N", "localhost"], self.path("slurmd.out"))
        deadline = time.monotonic() + START_TIMEOUT_S
        state = "?"
        while True:
            self.check_alive()
            r = self.run(["sinfo", "--noheader", "--nodes=localhost", "--format=%T"], timeout=20, check=False)
            state = (r.stdout.strip() or r.stderr.strip() or "?").splitlines()[0]
            if r.returncode == 0 and state == "idle":
                log("node localhost is idle")
                return
            if time.monotonic() > deadline:
                raise Failure("the node was not idle within %d s (sinfo: %s); logs:\n%s"
                              % (START_TIMEOUT_S, state, self.logs_tails()))
            time.sleep(0.5)

    # --- the export ---------------------------------------------------------------------------
    def cli_run(self, *args, timeout=120):
        return self.run([self.cli, *args], timeout=timeout)

    def sbatch(self, name, array, *args):
        """Starts `sbatch --wait` of the farm script; returns (Popen, log pattern)."""
        logs = self.path("joblogs", name + "-%a.log")
        cmd = ["sbatch", "--wait", "--array=" + array, "--parsable", "--job-name=" + name,
               "--cpus-per-task=1", "--mem=256M", "--time=5", "--chdir=" + self.tmp, "--output=" + logs,
               self.script, *args]
        p = subprocess.Popen(cmd, env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             preexec_fn=_die_with_parent)
        self.clients.append(p)
        return p, logs

    def finish(self, p, what, deadline):
        try:
            out, err = p.communicate(timeout=max(1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
            raise Failure("%s did not finish within %d s; squeue:\n%s\nlogs:\n%s"
                          % (what, JOB_TIMEOUT_S, self.run(["squeue"], check=False).stdout, self.logs_tails()))
        return p.returncode, out.strip(), err.strip()

    def test(self, formats):
        project = self.path("shot.ugproj")
        self.cli_run("new", project, "--size", "96x64", "--mm", "24x16", "--frames", str(FRAMES),
                     "--layers", "2", "--fill")
        info = json.loads(self.cli_run("info", project, "--json").stdout)
        shot = info["scenes"][0]["shots"][0]
        if "timeline_frames" not in shot:
            raise Failure("info --json has no timeline_frames for the shot: %s" % shot)
        timeline = shot["timeline_frames"]
        log("project: %d drawings, %d timeline frames" % (shot["frames"], timeline))
        os.mkdir(self.path("joblogs"))
        os.mkdir(self.path("bad"))

        # The local export, per format, into out-FMT/, then moved to local-FMT/: the farm writes
        # to the very same paths (DPX keeps the file name it was written under in its header).
        local = {}
        for fmt in formats:
            out = self.path("out-" + fmt)
            os.mkdir(out)
            self.cli_run("export", project, "--format", fmt, "--out", os.path.join(out, "f_####." + fmt))
            os.rename(out, self.path("local-" + fmt))
            os.mkdir(out)
            local[fmt] = sorted(os.listdir(self.path("local-" + fmt)))
            if len(local[fmt]) != timeline:
                raise Failure("the local %s export wrote %d files, expected %d: %s"
                              % (fmt, len(local[fmt]), timeline, local[fmt]))

        # One array job per format: no --frames, so each task also reads the range from
        # info --json. Beside them, a job that must fail (a range past the shot's end): its exit
        # status must come back through sbatch --wait.
        self.env["UG_CLI"] = self.cli
        t0 = time.monotonic()
        deadline = t0 + JOB_TIMEOUT_S
        jobs = {fmt: self.sbatch("export-" + fmt, "0-%d" % (CHUNKS - 1), project,
                                 self.path("out-" + fmt, "f_####." + fmt), fmt) for fmt in formats}
        bad, bad_logs = self.sbatch("bad", "0", "--frames", "1-%d" % (timeline + 5), "--chunks", "1",
                                    project, self.path("bad", "f_####.png"), "png")
        task_log = lambda pattern, i: pattern.replace("%a", str(i))
        for fmt, (p, logs) in jobs.items():
            rc, out, err = self.finish(p, "the %s array job" % fmt, deadline)
            if rc != 0:
                tails = "\n".join("%s:\n%s" % (os.path.basename(task_log(logs, i)), tail(task_log(logs, i)))
                                  for i in range(CHUNKS))
                raise Failure("sbatch --wait of the %s job exited %d (job %s): %s\n%s\ndaemon logs:\n%s"
                              % (fmt, rc, out, err, tails, self.logs_tails()))
            log("%s array job %s: %d tasks done after %.1f s" % (fmt, out, CHUNKS, time.monotonic() - t0))
        rc, out, err = self.finish(bad, "the failing job", deadline)
        with open(task_log(bad_logs, 0), errors="replace") as f:
            bad_text = f.read()
        if rc != 1 or "outside the shot's frames" not in bad_text:
            raise Failure("a task exporting past the shot's end: sbatch --wait exited %d (expected 1, "
                          "underglass-cli's status); its log:\n%s" % (rc, tail(task_log(bad_logs, 0))))
        log("a failing task's exit status 1 came back through sbatch --wait")

        for fmt, (_, logs) in jobs.items():
            # Each task took a contiguous, non-empty part; together they cover 1..timeline once.
            covered = []
            for i in range(CHUNKS):
                with open(task_log(logs, i), errors="replace") as f:
                    text = f.read()
                m = re.search(r"task %d of %d: frames (\d+)-(\d+) of 1-%d" % (i, CHUNKS, timeline), text)
                if not m:
                    raise Failure("%s task %d's log does not name its chunk:\n%s" % (fmt, i, tail(task_log(logs, i))))
                covered += range(int(m.group(1)), int(m.group(2)) + 1)
            if covered != list(range(1, timeline + 1)):
                raise Failure("the %s chunks cover %s, not 1..%d in order" % (fmt, covered, timeline))

            farm = sorted(os.listdir(self.path("out-" + fmt)))
            if farm != local[fmt]:
                raise Failure("the farm wrote %s, the local export %s" % (farm, local[fmt]))
            for name in farm:
                r = subprocess.run(["cmp", self.path("local-" + fmt, name), self.path("out-" + fmt, name)],
                                   capture_output=True, text=True)
                if r.returncode != 0:
                    raise Failure("%s differs between the farm and the local export: %s"
                                  % (name, (r.stdout + r.stderr).strip()))
            log("%s: %d frames from %d chunks equal the local export byte for byte" % (fmt, len(farm), CHUNKS))

    # --- teardown ---------------------------------------------------------------------------
    def stop(self):
        for p in self.clients:  # an sbatch --wait cut short
            if p.poll() is None:
                p.kill()
                p.communicate()
        # Cancel whatever is still in this private cluster (a job cut short by a failure or a
        # timeout), so that slurmd ends the job's processes before it goes itself.
        if any(n == "slurmctld" and p.poll() is None for n, p, _ in self.daemons):
            try:
                jobs = subprocess.run(["squeue", "--noheader", "--format=%A"], env=self.env,
                                      capture_output=True, text=True, timeout=20).stdout.split()
                if jobs:
                    log("cancelling job(s) %s" % " ".join(jobs))
                    subprocess.run(["scancel", *jobs], env=self.env, capture_output=True, timeout=20)
                    deadline = time.monotonic() + 20
                    while time.monotonic() < deadline:
                        r = subprocess.run(["squeue", "--noheader"], env=self.env, capture_output=True,
                                           text=True, timeout=20)
                        if r.returncode != 0 or not r.stdout.strip():
                            break
                        time.sleep(0.5)
            except (OSError, subprocess.TimeoutExpired) as e:
                log("could not cancel the job(s): %s" % e)
        for name, p, _ in reversed(self.daemons):  # slurmd, slurmctld, munged
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(STOP_TIMEOUT_S)
                except subprocess.TimeoutExpired:
                    log("%s (pid %d) ignored SIGTERM for %d s; killing it" % (name, p.pid, STOP_TIMEOUT_S))
                    p.kill()
                    p.wait()
                log("stopped %s (pid %d)" % (name, p.pid))
        if os.environ.get("UG_FARM_KEEP") == "1":
            log("kept " + self.tmp)
        else:
            shutil.rmtree(self.tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True)
    ap.add_argument("--script", required=True)
    ap.add_argument("--formats", default="exr,png",
                    help="comma-separated export formats, each exported on the farm and compared (default exr,png)")
    a = ap.parse_args()
    formats = [f for f in a.formats.split(",") if f]
    if not formats or any(f not in ("exr", "tiff", "png", "dpx") for f in formats):
        ap.error("--formats takes exr, tiff, png, dpx")

    if os.geteuid() != 0:
        print("farm: FAIL: this test runs a private Slurm whose daemons run as root (SlurmUser=root); "
              "run it as root (CI does)", file=sys.stderr)
        return 1
    missing = [t for t in ("munged", "munge", "unmunge", "slurmctld", "slurmd", "sbatch", "sinfo", "squeue",
                           "scancel", "cmp") if not shutil.which(t)]
    if missing:
        print("farm: FAIL: missing %s; install the Debian packages slurmctld slurmd slurm-client munge "
              "(scripts/packages.txt)" % " ".join(missing), file=sys.stderr)
        return 1
    for f, what in ((a.cli, "underglass-cli"), (a.script, "the Slurm script")):
        if not os.access(f, os.X_OK):
            print("farm: FAIL: %s (%s) is missing or not executable" % (f, what), file=sys.stderr)
            return 1

    def on_signal(signum, _frame):
        raise Failure("interrupted by signal %d" % signum)
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)

    t0 = time.monotonic()
    farm = Farm(os.path.abspath(a.cli), os.path.abspath(a.script))
    rc = 0
    try:
        farm.start_munge()
        farm.start_slurm()
        farm.test(formats)
        log("PASS in %.1f s" % (time.monotonic() - t0))
    except Failure as e:
        print("farm: FAIL: %s" % e, file=sys.stderr)
        rc = 1
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        farm.stop()
    return rc


if __name__ == "__main__":
    sys.exit(main())
