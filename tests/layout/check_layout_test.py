#!/usr/bin/env python3
"""Tests of check_layout.py on small generated trees: each rule must catch what it is for
and pass what it allows (run by ctest as LayoutTest.CheckerCatchesViolations)."""
import os
import subprocess
import sys
import tempfile
import unittest

CHECKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_layout.py")


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def run(root, what):
    r = subprocess.run([sys.executable, CHECKER, root, what], capture_output=True, text=True)
    return r.returncode, r.stdout


def function(name, body_lines):
    return f"int {name}(int x) {{\n" + "  x += 1;\n" * body_lines + "  return x;\n}\n"


class IncludesTest(unittest.TestCase):
    def test_downward_include_passes(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "src/model/a.cc", '#include "railfreq/core/text.h"\n#include "model/internal/b.h"\n')
            write(root, "tests/model/a_test.cc", '#include "railfreq/timesim/integrator.h"\n#include "support/x.h"\n')
            self.assertEqual(run(root, "includes")[0], 0)

    def test_upward_include_fails(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "src/contact/a.cc", '#include "railfreq/report/svg_plot.h"\n')
            code, out = run(root, "includes")
            self.assertEqual(code, 1)
            self.assertIn("src/contact/a.cc:1: 'contact' includes 'railfreq/report/svg_plot.h' of a higher layer", out)

    def test_sibling_include_fails(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "include/railfreq/psd/a.h", '\n#include "railfreq/track/beam.h"\n')
            code, out = run(root, "includes")
            self.assertEqual(code, 1)
            self.assertIn("include/railfreq/psd/a.h:2:", out)
            self.assertIn("a sibling", out)

    def test_private_header_of_another_module_fails(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "src/studies/a.cc", '#include "report/internal/svg_text.h"\n')
            code, out = run(root, "includes")
            self.assertEqual(code, 1)
            self.assertIn("a private header of 'report'", out)

    def test_application_headers_are_for_programs_only(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "programs/p.cc", '#include "app/program_main.h"\n')
            self.assertEqual(run(root, "includes")[0], 0)
            write(root, "src/studies/a.cc", '#include "app/program_main.h"\n')
            code, out = run(root, "includes")
            self.assertEqual(code, 1)
            self.assertIn("src/studies/a.cc:1:", out)

    def test_lower_layer_test_may_not_reach_studies(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "tests/analysis/a_test.cc", '#include "railfreq/studies/stability_study.h"\n')
            code, out = run(root, "includes")
            self.assertEqual(code, 1)
            self.assertIn("tests/analysis/a_test.cc:1:", out)

    def test_support_header_bound(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "tests/support/v.h", '#include "railfreq/tsc/full/full_program.h"\n')
            write(root, "tests/support/v.cc", '#include "railfreq/tsc/full/full_program.h"\n')
            code, out = run(root, "includes")
            self.assertEqual(code, 1)
            self.assertIn("tests/support/v.h:1:", out)
            self.assertNotIn("tests/support/v.cc", out)

    def test_unknown_module_fails(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "src/presets/a.cc", "\n")
            self.assertEqual(run(root, "includes")[0], 1)


class LengthTest(unittest.TestCase):
    def test_file_of_801_lines_fails_800_passes(self):
        with tempfile.TemporaryDirectory() as root:
            write(root, "src/model/ok.cc", "\n" * 800)
            self.assertEqual(run(root, "files")[0], 0)
            write(root, "src/model/long.cc", "\n" * 801)
            code, out = run(root, "files")
            self.assertEqual(code, 1)
            self.assertIn("src/model/long.cc:801: 801 lines", out)

    def test_function_of_151_lines_fails_150_passes(self):
        with tempfile.TemporaryDirectory() as root:
            # function(): signature + body + return + brace = body_lines + 3 lines.
            write(root, "src/model/a.cc", "namespace railfreq::model {\n" + function("Short", 147) + "}\n")
            self.assertEqual(run(root, "functions")[0], 0)
            write(root, "src/model/b.cc",
                  "namespace railfreq::model {\nnamespace {\nstruct S {\n  int Member() const {\n"
                  "    return 1;\n  }\n};\n}  // namespace\n" + function("Long", 148) + "}\n")
            code, out = run(root, "functions")
            self.assertEqual(code, 1)
            self.assertIn("src/model/b.cc:9: function Long is 151 lines", out)
            self.assertNotIn("Member", out)

    def test_braces_in_strings_and_comments_are_ignored(self):
        with tempfile.TemporaryDirectory() as root:
            text = ('void F() {\n  const char* s = "{{{";\n  // }\n  /* { */\n'
                    '  const char* r = R"X({)X";\n}\n' + function("G", 160))
            write(root, "programs/p.cc", text)
            code, out = run(root, "functions")
            self.assertEqual(code, 1)
            self.assertIn("programs/p.cc:7: function G is 163 lines", out)
            self.assertNotIn("function F", out)


if __name__ == "__main__":
    unittest.main()
