"""Scenes: the TOML description (``schema``), images and mip chains (``images``, ``textures``),
the CPU rasteriser (``raster``) and the interpreter run of a scene (``run``)."""
