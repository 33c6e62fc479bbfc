#!/usr/bin/env python3
"""Rebuilds a `mien farm` job with PyOutline and prints PyOutline's own job specification.

OpenCue's reference client writes the same layers, ranges, chunks, commands and
LAYER_ON_LAYER dependencies as `mien farm`; comparing the two (docs/farm.md, "What was
validated") checks mien's writer against OpenCue's serializer, not only against the DTD.

    pip install opencue-pyoutline packaging
    python3 pyoutline_crosscheck.py job.xml > pyoutline_job.xml
"""
import sys
import xml.etree.ElementTree as ElementTree


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: pyoutline_crosscheck.py JOB.xml")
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
    print(outline.backend.cue.serialize_simple(launcher))


if __name__ == "__main__":
    main()
