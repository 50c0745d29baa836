"""Pictures of a design: the meshcat viewer, matplotlib plots and offscreen rendered playback.

* :mod:`.viewer`: :class:`~facekit.viz.viewer.FaceViewer`, regions, control points and bounds,
  weight heat maps, blendshape target vs reached, playback; static HTML without a server.
* :mod:`.plots`: per-region violins, coefficient timelines over a waveform, actuator traces.
* :mod:`.render`: software rasteriser and MP4 (H.264 + AAC) writer.
* :mod:`.playback`: a coefficient sequence driven through IK and the servo simulator.

Submodules import matplotlib and meshcat only when used.
"""
