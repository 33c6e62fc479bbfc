#!/usr/bin/env python3
"""Rebuilds a `mien farm` job with PyOutline and compares PyOutline's job specification of it
with mien's: show, shot, user, job name, each layer's name, type, command, range and chunk,
and each dependency. Checks mien's writer against OpenCue's own serializer, not only against
the DTD (docs/farm.md, "What was validated"). Exit status 1 when they differ.

    pip install opencue-pyoutline packaging
    python3 pyoutline_crosscheck.py job.xml [pyoutline_job.xml]   # optionally keep PyOutline's file
"""
import sys
import xml.etree.ElementTree as ElementTree


def summary(spec):
    """What both writers must agree on, as comparable tuples."""
    job = spec.find("job")
    items = [("spec", spec.findtext("show"), spec.findtext("shot"), spec.findtext("user"),
              job.get("name"))]
    for layer in job.find("layers"):
        items.append(("layer", layer.get("name"), layer.get("type"), layer.findtext("cmd"),
                      layer.findtext("range"), layer.findtext("chunk")))
    for depend in spec.iter("depend"):
        items.append(("depend", depend.get("type"), depend.get("anyframe")) +
                     tuple(depend.findtext(tag) for tag in
                           ("depjob", "deplayer", "onjob", "onlayer")))
    return items


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: pyoutline_crosscheck.py JOB.xml [PYOUTLINE_JOB.xml]")
    import outline
    import outline.backend.cue
    import outline.cuerun
    import outline.depend
    from outline.modules.shell import Shell

    spec = ElementTree.parse(sys.argv[1]).getroot()
    job = spec.find("job")
    show, shot, user = (spec.findtext(tag) for tag in ("show", "shot", "user"))
    layers = {}
    # PyOutline leaves out layers outside the outline's range: give it every layer's frames.
    frames = ",".join(element.findtext("range") for element in job.find("layers"))
    job_outline = outline.Outline(job.get("name"), frame_range=frames, shot=shot, show=show,
                                  user=user)
    for element in job.find("layers"):
        # A command given as one string is written as it is: one shell line.
        layer = Shell(element.get("name"), command=element.findtext("cmd"),
                             range=element.findtext("range"),
                             chunk=int(element.findtext("chunk")))
        layers[layer.get_name()] = layer
        job_outline.add_layer(layer)
    for depend in spec.iter("depend"):
        layers[depend.findtext("deplayer")].depend_on(
            layers[depend.findtext("onlayer")], outline.depend.DependType.LayerOnLayer)
    launcher = outline.cuerun.OutlineLauncher(job_outline, user=user, show=show, shot=shot)
    theirs = outline.backend.cue.serialize_simple(launcher)
    if len(sys.argv) == 3:
        with open(sys.argv[2], "w", encoding="utf-8") as out:
            out.write(theirs)
    ours, pyoutline = summary(spec), summary(ElementTree.fromstring(theirs))
    if ours != pyoutline:
        for mine, other in zip(ours, pyoutline):
            if mine != other:
                print("mien farm: %s\nPyOutline: %s" % (mine, other))
        sys.exit("pyoutline_crosscheck: %s: PyOutline writes another job" % sys.argv[1])
    print("pyoutline_crosscheck: %s: PyOutline writes the same %d layers and %d dependencies"
          % (sys.argv[1], sum(item[0] == "layer" for item in ours),
             sum(item[0] == "depend" for item in ours)))


if __name__ == "__main__":
    main()
