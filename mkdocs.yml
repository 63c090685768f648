# The documentation site: `make docs` builds it into build/site from this
# repository alone (the reference pages are generated from the registry, the
# bindings and the headers by scripts/docs/hooks.py).
site_name: ORCA
site_description: A whole-body reactive controller for robots, solving a quadratic program each control cycle
docs_dir: docs
site_dir: build/site
strict: true

theme:
  name: material
  font: false          # no web fonts: the site works offline
  features:
    - navigation.sections
    - navigation.top
    - navigation.indexes
    - search.highlight
    - content.code.copy

markdown_extensions:
  - toc:
      permalink: true
      toc_depth: 3     # a reference's methods stay out of the table of contents
  - tables
  - admonition
  - attr_list
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

hooks:
  - scripts/docs/hooks.py

extra_css:
  - assets/katex/katex.min.css
  - stylesheets/extra.css

validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn

nav:
  - Home: index.md
  - Getting started:
      - Installation: install.md
      - From Python: python.md
      - From C++: cpp.md
      - The command line: cli.md
  - Concepts:
      - The optimisation problem: concepts/problem.md
      - The dynamics equation: concepts/dynamics.md
      - Contacts and friction: concepts/contacts.md
      - Joint limits: concepts/joint-limits.md
      - Collision avoidance: concepts/collisions.md
      - Walking: concepts/walking.md
      - Resolution strategies: concepts/strategies.md
      - The reduced problem, soft constraints, the fallback: concepts/reduction.md
  - Tutorials:
      - scenarios.md
      - panda_reach: tutorials/panda_reach.md
      - ur5_pick: tutorials/ur5_pick.md
      - panda_priorities: tutorials/panda_priorities.md
      - talos_balance: tutorials/talos_balance.md
      - talos_one_leg: tutorials/talos_one_leg.md
      - go1_stand: tutorials/go1_stand.md
      - go1_three_legs: tutorials/go1_three_legs.md
      - go1_crawl: tutorials/go1_crawl.md
      - panda_obstacle: tutorials/panda_obstacle.md
      - talos_self_collision: tutorials/talos_self_collision.md
      - talos_walk: tutorials/talos_walk.md
      - talos_walk_turn: tutorials/talos_walk_turn.md
      - talos_walk_push: tutorials/talos_walk_push.md
      - talos_walk_replan: tutorials/talos_walk_replan.md
  - Guides:
      - What the library offers: library.md
      - Writing a task or a constraint: extending.md
      - The live view and the log: viewer.md
      - Configuration (YAML): configuration.md
      - The robots: robots.md
  - Reference:
      - YAML types: reference/yaml.md
      - Python API:
          - reference/python/index.md
          - orca.math: reference/python/math.md
          - orca.robot: reference/python/robot.md
          - orca.common: reference/python/common.md
          - orca.trajectory: reference/python/trajectory.md
          - orca.task: reference/python/task.md
          - orca.constraint: reference/python/constraint.md
          - orca.optim: reference/python/optim.md
          - orca.locomotion: reference/python/locomotion.md
          - orca.runtime: reference/python/runtime.md
          - orca.scenario: reference/python/scenario.md
          - orca.mujoco_bridge: reference/python/mujoco_bridge.md
          - orca.log: reference/python/log.md
          - orca.viewer: reference/python/viewer.md
      - C++ API:
          - reference/cpp/index.md
          - common: reference/cpp/common.md
          - math: reference/cpp/math.md
          - robot: reference/cpp/robot.md
          - servo: reference/cpp/servo.md
          - trajectory: reference/cpp/trajectory.md
          - formulation: reference/cpp/formulation.md
          - task: reference/cpp/task.md
          - constraint: reference/cpp/constraint.md
          - optim: reference/cpp/optim.md
          - strategy: reference/cpp/strategy.md
          - controller: reference/cpp/controller.md
          - locomotion: reference/cpp/locomotion.md
          - runtime: reference/cpp/runtime.md
          - configuration: reference/cpp/configuration.md
  - Performance and reliability:
      - Benchmark: benchmark.md
      - Reliability: reliability.md
      - Build time and memory: build.md
  - Architecture: architecture.md
  - Changelog: changelog.md
