site_name: pkmkit
site_description: Kinetostatics and stiffness of parallel kinematic machines, on Pinocchio
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Your own machine: own-machine.md
  - User guide: guide.md
  - Design files: design-format.md
  - Design studies: study-format.md
  - Models and equations: models.md
  - Routes: routes.md
  - Command line: cli.md
  - Reading the figures: figures.md
  - Performance: performance.md
  - API reference: api.md
  - Conventions: design-notes.md
  - Architecture: architecture.md
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            extensions:
              - docs/sphinx_roles.py:SphinxRoles
            docstring_style: google
            show_source: false
            members_order: source
            heading_level: 3
            show_signature_annotations: true
            separate_signature: true
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
