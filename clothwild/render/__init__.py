"""Preview pictures: a small z-buffered triangle rasterizer (numpy only) and image helpers.

:mod:`clothwild.render.raster` holds the cameras (:class:`~clothwild.render.raster.Camera`,
orthographic or pinhole), the rasterizer (:func:`~clothwild.render.raster.rasterize`), flat
Lambertian shading (:func:`~clothwild.render.raster.shade`,
:func:`~clothwild.render.raster.render_meshes`), picture grids
(:func:`~clothwild.render.raster.image_grid`) and atomic PNG writing
(:func:`~clothwild.render.raster.save_png`). It is used for the README's pictures and the
``--preview`` images; nothing here needs a GPU, OpenGL or torch.
"""
