// JUnit XML: one testcase per case, failures carry the figures and the verdict, and the
// file stays well-formed XML whatever the names and messages hold.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/report/JUnitReport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {
using ::testing::HasSubstr;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A case whose images differ by one pixel of 0.5 in red, judged by the "exact" preset.
CaseResult differingCase(const std::string& name) {
  core::Image a(16, 16), b(16, 16);
  for (float& v : a.rgba) v = 1.0f;
  b.rgba = a.rgba;
  b.pixel(5, 7)[0] = 0.5f;
  const compare::Comparison c = compare::compare(a, b);
  CaseResult r;
  r.name = name;
  r.tolerance = presetTolerance("exact");
  r.metrics = c.metrics;
  r.verdict = judge(c, a, b, r.tolerance);
  r.updateCommand = "phongdiff regress s.json --out o --case " + name + " --update";
  r.seconds = 0.25;
  return r;
}

CaseResult passingCase(const std::string& name) {
  core::Image a(16, 16);
  const compare::Comparison c = compare::compare(a, a);
  CaseResult r;
  r.name = name;
  r.tolerance = presetTolerance("exact");
  r.metrics = c.metrics;
  r.verdict = judge(c, a, a, r.tolerance);
  return r;
}

TEST(JUnitTest, OneTestcasePerCaseAndAFailureOnlyForTheFailingOne) {
  const std::string x = junitXml("suite", {passingCase("a"), differingCase("b"), passingCase("c")});
  EXPECT_EQ(count(x, "<testcase "), 3);
  EXPECT_EQ(count(x, "<failure "), 1);
  EXPECT_THAT(x, HasSubstr("classname=\"suite\" name=\"b\" time=\"0.250\">")) << x;
  EXPECT_THAT(x, HasSubstr("failures=\"1\""));
  const auto failure = x.find("<failure message=\"");
  const std::string msg = x.substr(failure, x.find("\"", failure + 18) - failure);
  EXPECT_THAT(msg, HasSubstr("max error 0.5 at (5, 7)")) << msg;
  EXPECT_THAT(msg, HasSubstr("PSNR")) << msg;
  EXPECT_THAT(msg, HasSubstr("FAIL")) << msg;
  EXPECT_THAT(msg, HasSubstr("--case b --update")) << msg;
}

TEST(JUnitTest, CaseThatCouldNotRunFailsWithItsError) {
  CaseResult r;
  r.name = "cmd";
  r.error = "the command exited with status 3: boom";
  const std::string x = junitXml("s", {r});
  EXPECT_THAT(x, HasSubstr("message=\"the command exited with status 3: boom\"")) << x;
}

TEST(JUnitTest, EscapesMarkupAndDropsWhatXmlCannotHold) {
  EXPECT_EQ(xmlEscape("a<b>&\"c'\x01\td"), "a&lt;b&gt;&amp;&quot;c&#39;?\td");
}

TEST(JUnitTest, PythonsXmlParserReadsTheFile) {
  if (std::system("python3 -c 'import xml.etree.ElementTree' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 is not installed";
  test::TempDir dir;
  CaseResult odd = differingCase("b");
  odd.name = "x<&>\"'y";
  odd.error = "stderr said <html> & \"quotes\" \x02";
  const std::string path = dir.file("junit.xml");
  writeJUnit(path, "suite <&>", {passingCase("a"), odd});
  const std::string script = dir.write("check.py", R"(import sys, xml.etree.ElementTree as E
root = E.parse(sys.argv[1]).getroot()
cases = root.findall('./testsuite/testcase')
assert [c.get('name') for c in cases] == ['a', 'x<&>"\'y'], [c.get('name') for c in cases]
assert cases[0].find('failure') is None
assert cases[1].find('failure').get('message').startswith('stderr said <html> & "quotes" ?')
assert root.find('testsuite').get('name') == 'suite <&>'
)");
  EXPECT_EQ(std::system(("python3 '" + script + "' '" + path + "'").c_str()), 0);
}

}  // namespace
}  // namespace phongdiff::report
