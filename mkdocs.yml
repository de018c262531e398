# `make docs` builds this site into site/ (strict: any warning fails the build).
# Pages under reference/, api/, book-map.md, gallery.md and gallery/*.png are
# generated at build time by docs/hooks.py from the code itself (the scene
# schema, the CLI's parser, the docstrings, the gallery registry, FEATURES.md
# and docs/book_map.toml); the tutorial pages include the real source files.
site_name: sintesis
site_description: Image synthesis and animation on the programmable OpenGL pipeline, after "Síntesis de imagen y animación".
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: false   # the built site also works opened from disk (file://)

exclude_docs: |
  *.py
  *.toml
  __pycache__/

theme:
  name: material
  font: false               # system fonts: the site needs nothing from the network, even to be viewed
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - toc.follow
  palette:
    scheme: default
    primary: indigo

plugins:
  - search
  - offline
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_symbol_type_heading: true
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: false
            merge_init_into_class: true
            separate_signature: false
            show_signature_annotations: true
            heading_level: 2

hooks:
  - docs/hooks.py

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  nav:
    not_found: warn
    omitted_files: warn

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.superfences
  - pymdownx.highlight:
      anchor_linenums: false
      line_spans: __span
  - pymdownx.inlinehilite

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Tutorial (the book, chapter by chapter):
      - tutorial/index.md
      - 1 OpenGL and GLSL: tutorial/01-opengl-and-glsl.md
      - 2 Polygonal modelling: tutorial/02-modelling.md
      - 3 Geometric transformations: tutorial/03-transformations.md
      - 4 Viewing in 3D: tutorial/04-viewing.md
      - 5 Lighting and shading: tutorial/05-lighting.md
      - 6 2D textures: tutorial/06-textures.md
      - 7 Visual realism: tutorial/07-realism.md
      - 8 Advanced textures: tutorial/08-advanced-textures.md
      - 9 Image processing: tutorial/09-image-processing.md
      - 10 Interaction: tutorial/10-interaction.md
      - 11 Curves and surfaces: tutorial/11-curves.md
      - 12 Animation: tutorial/12-animation.md
      - Write your own shaders: tutorial/shaders.md
      - Teaching overlays: tutorial/overlays.md
  - Book map: book-map.md
  - Gallery: gallery.md
  - Notebooks: notebooks.md
  - Performance: performance.md
  - Architecture:
      - The layers: architecture.md
      - Adding a technique: techniques.md
  - Reference:
      - Scene files: reference/scene-file.md
      - Command line: reference/cli.md
      - API reference: api/index.md
  - Installing and building: distribution.md
  - Changelog: changelog.md
