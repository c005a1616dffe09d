"""A one-node Slurm on this machine, private to one test: munged, slurmctld and slurmd with
every socket, port, state and log file under the test's own folder, stopped at the end.

    with LocalSlurm(folder) as slurm:
        job = slurm.sbatch(["--time=1", "job.sh"])
        slurm.wait([job], timeout=600)
        slurm.jobs()          # {job id: (state, exit code, ...)} from the controller

Nothing outside the folder is touched and nothing leaves the machine: the daemons listen on
free ports chosen at start, jobs run as the calling user.  Unavailable() says why Slurm
cannot be started here (the tests skip with that message), or None.
"""
import os
import shutil
import signal
import socket
import subprocess
import time

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "sinfo", "scancel")


def _find(name):
    for d in ("", "/usr/sbin/", "/sbin/"):
        path = shutil.which(d + name) if d else shutil.which(name)
        if path:
            return path
    return None


def unavailable():
    """why a private Slurm cannot run here, or None"""
    missing = [d for d in DAEMONS if not _find(d)]
    if missing:
        return ("Slurm is not installed (missing " + ", ".join(missing) +
                "; tools/setup installs munge, slurmctld, slurmd and slurm-client)")
    if os.geteuid() != 0:
        return "a private slurmd must run as root to start jobs (this test runs as a user)"
    return None


def _free_ports(n):
    socks = []
    for _ in range(n):
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        socks.append(s)
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


class LocalSlurm:
    def __init__(self, folder, cpus=None):
        self.dir = os.path.abspath(folder)
        self.cpus = cpus or os.cpu_count() or 1
        self.host = socket.gethostname().split(".")[0]
        self.conf = os.path.join(self.dir, "slurm.conf")
        self.munge_socket = os.path.join(self.dir, "munge", "munge.socket")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        for k in [k for k in self.env if k.startswith("SLURM_") and k != "SLURM_CONF"]:
            del self.env[k]    # a test started inside a Slurm job must not inherit its job
        self.procs = []

    def _path(self, *parts):
        return os.path.join(self.dir, *parts)

    def _write_conf(self):
        ctld, slurmd = _free_ports(2)
        lines = {
            "ClusterName": "grancoh", "SlurmctldHost": self.host,
            "SlurmctldPort": ctld, "SlurmdPort": slurmd,
            "SlurmUser": "root", "SlurmdUser": "root",
            "AuthType": "auth/munge", "CredType": "cred/munge",
            "AuthInfo": "socket=" + self.munge_socket,
            "StateSaveLocation": self._path("state"), "SlurmdSpoolDir": self._path("spool"),
            "SlurmctldPidFile": self._path("slurmctld.pid"), "SlurmdPidFile": self._path("slurmd.pid"),
            "SlurmctldLogFile": self._path("slurmctld.log"), "SlurmdLogFile": self._path("slurmd.log"),
            # no cgroups: the plain process tracker works in containers and VMs alike
            "ProctrackType": "proctrack/linuxproc", "TaskPlugin": "task/none",
            "SelectType": "select/cons_tres", "SelectTypeParameters": "CR_Core",
            "SchedulerType": "sched/backfill", "MpiDefault": "none", "ReturnToService": 2,
            "JobCompType": "jobcomp/none", "AccountingStorageType": "accounting_storage/none",
            "JobAcctGatherType": "jobacct_gather/none",
            "KillWait": 10, "MinJobAge": 3600,
        }
        with open(self.conf, "w") as f:
            for k, v in lines.items():
                f.write(f"{k}={v}\n")
            f.write(f"NodeName={self.host} CPUs={self.cpus} RealMemory=1000 State=UNKNOWN\n")
            f.write(f"PartitionName=local Nodes={self.host} Default=YES MaxTime=INFINITE State=UP\n")

    def start(self, timeout=60):
        for d in ("state", "spool", "munge"):
            os.makedirs(self._path(d), exist_ok=True)
        os.chmod(self._path("munge"), 0o755)
        key = self._path("munge", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        self._write_conf()
        self._daemon([_find("munged"), "-F", "-f", "--socket=" + self.munge_socket, "--key-file=" + key,
                      "--log-file=" + self._path("munge", "munged.log"),
                      "--pid-file=" + self._path("munge", "munged.pid"),
                      "--seed-file=" + self._path("munge", "munged.seed")])
        self._until(lambda: os.path.exists(self.munge_socket), timeout, "munged's socket")
        self._daemon([_find("slurmctld"), "-D", "-i", "-f", self.conf])
        self._daemon([_find("slurmd"), "-D", "-f", self.conf, "-N", self.host])
        self._until(self._node_ready, timeout, "the node to register with slurmctld")
        return self

    def _daemon(self, cmd):
        log = open(self._path(os.path.basename(cmd[0]) + ".out"), "w")
        self.procs.append(subprocess.Popen(cmd, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                           stdin=subprocess.DEVNULL, start_new_session=True))

    def _until(self, ready, timeout, what):
        end = time.time() + timeout
        while time.time() < end:
            for p in self.procs:
                if p.poll() is not None:
                    raise RuntimeError(f"{p.args[0]} exited ({p.returncode}) while waiting for {what}; "
                                       f"logs in {self.dir}")
            if ready():
                return
            time.sleep(0.5)
        raise RuntimeError(f"timed out waiting for {what}; logs in {self.dir}")

    def _node_ready(self):
        out = self.run(["sinfo", "-h", "-N", "-o", "%t"], check=False)
        return out.returncode == 0 and out.stdout.strip() in ("idle", "mix", "alloc")

    def run(self, cmd, check=True):
        cmd = [_find(cmd[0])] + list(cmd[1:])
        return subprocess.run(cmd, env=self.env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, check=check, timeout=60)

    def sbatch(self, args, env=None, cwd=None):
        """submit; returns the job id"""
        cmd = [_find("sbatch"), "--parsable"] + list(args)
        out = subprocess.run(cmd, env=dict(self.env, **(env or {})), cwd=cwd, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, timeout=60)
        if out.returncode != 0:
            raise RuntimeError("sbatch failed: " + out.stdout)
        return out.stdout.strip().split(";")[0]

    def jobs(self):
        """{job id: {field: value}} of every job the controller knows (scontrol show job)"""
        out = self.run(["scontrol", "-o", "show", "job"], check=False).stdout
        jobs = {}
        for line in out.splitlines():
            fields = dict(w.split("=", 1) for w in line.split() if "=" in w)
            if "JobId" in fields:
                jobs[fields["JobId"]] = fields
        return jobs

    def wait_idle(self, timeout, poll=5.0):
        """until no job is pending or running; returns the jobs"""
        end = time.time() + timeout
        while time.time() < end:
            jobs = self.jobs()
            if jobs and all(j.get("JobState") not in ("PENDING", "RUNNING", "CONFIGURING", "COMPLETING",
                                                      "REQUEUED", "RESIZING", "SUSPENDED")
                            for j in jobs.values()):
                return jobs
            time.sleep(poll)
        raise RuntimeError(f"jobs still running after {timeout} s: {self.jobs()}")

    def stop(self):
        if self.procs:
            self.run(["scancel", "--full", "--user", str(os.getuid())], check=False)
        for p in reversed(self.procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in reversed(self.procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        self.procs = []

    def __enter__(self):
        return self if self.procs else self.start()

    def __exit__(self, *exc):
        self.stop()
