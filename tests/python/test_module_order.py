"""scripts/check-module-order.py on small trees built here (the real tree is
still being put in order, so it is not checked by the tests yet)."""

import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "check-module-order.py"


def tree(root, files):
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return root


def check(root):
    return subprocess.run([sys.executable, str(SCRIPT), "--root", str(root)], capture_output=True, text=True)


# (A header holding nothing but one include would be a forwarding header.)
IN_ORDER = {
    "include/orca/orca.h": "#pragma once\n#include <orca/task/CartesianTask.h>\n",
    "include/orca/math/Types.h": "#pragma once\n#include <Eigen/Dense>\n",
    "include/orca/robot/RobotModel.h": "#pragma once\n#include <orca/math/Types.h>\nclass RobotModel;\n",
    "include/orca/task/CartesianTask.h": "#pragma once\n#include <orca/robot/RobotModel.h>\nclass CartesianTask;\n",
    "src/task/CartesianTask.cc": (
        '#include <orca/task/CartesianTask.h>\n\n#include "math/Gather.h"\n#include <vector>\n'
        "// #include <orca/configuration/Factory.h> is only a comment\n"
    ),
    "src/math/Gather.h": "#pragma once\n#include <orca/math/Types.h>\nvoid gather();\n",
    "src/configuration/Factory.cc": "#include <orca/task/CartesianTask.h>\n",
    "python/src/bind_task.cc": '#include "bindings.h"\n#include <orca/orca.h>\n',
    # Not checked: tests may include anything.
    "tests/cpp/test_task.cc": "#include <orca/configuration/Factory.h>\n",
}


def test_a_tree_in_order_passes(tmp_path):
    result = check(tree(tmp_path, IN_ORDER))
    assert result.returncode == 0, result.stdout
    assert "7 files checked, 7 includes checked, 0 forwarding headers" in result.stdout


def test_an_include_of_a_higher_module_fails_with_its_line(tmp_path):
    files = dict(IN_ORDER)
    files["src/task/CartesianTask.cc"] = "#include <orca/task/CartesianTask.h>\n#include <orca/configuration/Node.h>\n"
    result = check(tree(tmp_path, files))
    assert result.returncode == 1
    assert (
        "src/task/CartesianTask.cc:2: task includes configuration (<orca/configuration/Node.h>); "
        "task may include: common, math, robot, collision, servo, trajectory, formulation, task"
    ) in result.stdout
    assert "1 errors" in result.stdout


def test_a_private_include_of_a_higher_module_fails(tmp_path):
    files = dict(IN_ORDER)
    files["src/optim/ReducedProblem.h"] = "#pragma once\n"
    files["src/task/CartesianTask.cc"] = '#include <orca/task/CartesianTask.h>\n\n#include "optim/ReducedProblem.h"\n'
    result = check(tree(tmp_path, files))
    assert result.returncode == 1
    assert 'src/task/CartesianTask.cc:3: task includes optim ("optim/ReducedProblem.h")' in result.stdout


def test_a_forwarding_header_counts_as_its_target_module(tmp_path):
    files = dict(IN_ORDER)
    # common/Types.h moved to math: task may still include it through its old path.
    files["include/orca/common/Types.h"] = "#pragma once\n// Moved to math.\n#include <orca/math/Types.h>\n"
    files["src/task/CartesianTask.cc"] = "#include <orca/common/Types.h>\n"
    result = check(tree(tmp_path, files))
    assert result.returncode == 0, result.stdout
    assert "1 forwarding headers" in result.stdout

    # common/Node.h moved to configuration: robot may not reach it through common.
    files["include/orca/configuration/Node.h"] = "#pragma once\n"
    files["include/orca/common/Node.h"] = "/* Moved. */\n#pragma once\n\n#include <orca/configuration/Node.h>\n"
    files["src/robot/RobotModel.cc"] = "#include <orca/robot/RobotModel.h>\n#include <orca/common/Node.h>\n"
    result = check(tree(tmp_path, files))
    assert result.returncode == 1
    assert (
        "src/robot/RobotModel.cc:2: robot includes configuration "
        "(<orca/common/Node.h>, which forwards to <orca/configuration/Node.h>)"
    ) in result.stdout
    assert "2 forwarding headers" in result.stdout


def test_an_unknown_folder_fails(tmp_path):
    files = dict(IN_ORDER)
    files["src/planning/Planner.cc"] = "#include <orca/robot/RobotModel.h>\n"
    result = check(tree(tmp_path, files))
    assert result.returncode == 1
    assert "src/planning/: module planning is not in the order" in result.stdout
