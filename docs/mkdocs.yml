# The documentation site: `mkdocs build --strict -f docs/mkdocs.yml` (the docs dependency group).
# Offline by construction: no web fonts, the theme's assets and search index are built into the site.
site_name: wmrlab
site_description: Simulate, GA-tune and compare trajectory-tracking controllers for two-wheeled mobile robots
docs_dir: pages
site_dir: site
use_directory_urls: true
strict: true
theme:
  name: material
  font: false
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
extra:
  generator: false  # no link to the theme's home in every footer
hooks:
  - hooks/generated.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [../backend]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            merge_init_into_class: true
            filters: ["!^_"]
markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Tutorials:
      - Reproduce the thesis: tutorials/reproduce-thesis.md
      - Tune for your robot: tutorials/tune-for-your-robot.md
      - Write a controller plug-in: tutorials/write-a-plugin.md
      - Notebooks: tutorials/notebooks.md
  - How-to:
      - The wmrlab command: how-to/commands.md
      - Write a scenario: how-to/scenarios.md
      - The robot as it is built: how-to/realism.md
      - Validate in MuJoCo: how-to/mujoco.md
      - Identify your robot from its logs: how-to/robot-logs.md
      - Tune gains: how-to/tuning.md
      - Robustness campaigns: how-to/campaigns.md
      - A fair benchmark: how-to/benchmark.md
      - Export: how-to/export.md
      - Run a controller on the robot: how-to/deploy.md
      - Run the service: how-to/service.md
      - Use the dashboard: how-to/dashboard.md
      - Tokens and fair use: how-to/tokens.md
      - Deploy on several hosts: how-to/deployment.md
      - Add a built-in controller or trajectory: how-to/extending.md
  - The model: model.md
  - Explanation:
      - The physical bound: explanation/physical-bound.md
      - NMPC: explanation/nmpc.md
  - Reference:
      - Scenario: reference/scenario.md
      - Tuning: reference/tuning.md
      - Campaign: reference/campaign.md
      - Benchmark: reference/benchmark.md
      - Controllers: reference/controllers.md
      - Trajectories: reference/trajectories.md
      - REST API: reference/rest.md
      - Python API: reference/python.md
      - Source layout: reference/layout.md
