#!/usr/bin/env python3
"""Submits a job file that `mien farm` wrote to an OpenCue cuebot (docs/farm.md).

    pip install opencue-pycue
    CUEBOT_HOSTS=cuebot.example:8443 python3 submit_job.py job.xml

cuebot validates the file against its own DTD (the DOCTYPE names version 1.15), prefixes the
job's name with show-shot-user_ and prints nothing back but the names of the jobs it made.
"""
import os
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: submit_job.py JOB.xml   (the cuebot from $CUEBOT_HOSTS)")
    try:
        import opencue  # pycue: PyPI's opencue-pycue
    except ImportError:
        sys.exit("submit_job: needs pycue: pip install opencue-pycue")
    with open(sys.argv[1], encoding="utf-8") as job_file:
        spec = job_file.read()
    hosts = os.environ.get("CUEBOT_HOSTS")
    if hosts:
        opencue.Cuebot.setHosts(hosts.split(","))
    for job in opencue.api.launchSpecAndWait(spec):
        print("submitted %s" % job.name())


if __name__ == "__main__":
    main()
