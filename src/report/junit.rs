//! JUnit XML (quick-junit): one test suite per verdict category, one test case per verdict. Gated
//! verdicts pass or fail; informational ones are successes carrying their comparison in the
//! system-out, so CI dashboards show them without failing the build.

use super::{ReportError, ReportInput};
use crate::compare::{Category, Outcome};
use quick_junit::{NonSuccessKind, Property, Report, TestCase, TestCaseStatus, TestSuite};

/// The JUnit XML of a validation.
pub fn xml(inp: &ReportInput) -> Result<String, ReportError> {
    let mut report = Report::new(format!("ejecta validate {}", inp.suite));
    report.set_time(std::time::Duration::from_secs_f64(inp.wall_time_s.max(0.0)));
    for cat in [Category::Invariant, Category::Paper, Category::CrossCode] {
        let mut suite = TestSuite::new(format!("{}.{}", inp.suite, cat.label().replace([' ', '/'], "")));
        for v in inp.evaluation.verdicts.iter().filter(|v| v.category == cat) {
            let status = match v.outcome() {
                Outcome::Pass | Outcome::Info => TestCaseStatus::success(),
                Outcome::Fail => {
                    let mut s = TestCaseStatus::non_success(NonSuccessKind::Failure);
                    s.set_message(v.summary());
                    s.set_type("tolerance");
                    s.set_description(format!("{}\nreason: {}\nsource: {}", v.detail, v.reason, v.source));
                    s
                }
            };
            let mut tc = TestCase::new(v.name.clone(), status);
            tc.set_classname(v.check.clone());
            tc.set_system_out(format!("{}\n{}", v.summary(), v.detail));
            tc.add_property(Property::new("outcome", v.outcome_label()));
            tc.add_property(Property::new("gated", v.gated.to_string()));
            tc.add_property(Property::new("measured", v.measured_text.clone()));
            tc.add_property(Property::new("reference", v.reference_text.clone()));
            tc.add_property(Property::new("tolerance", v.tolerance.clone()));
            if let Some(g) = v.gap {
                tc.add_property(Property::new("gap", format!("{g} {}", v.unit)));
            }
            suite.add_test_case(tc);
        }
        if cat == Category::CrossCode && suite.tests == 0 {
            let mut tc = TestCase::new("no cross-code values recorded", TestCaseStatus::skipped());
            tc.set_classname("xcode");
            suite.add_test_case(tc);
        }
        report.add_test_suite(suite);
    }
    report.to_string().map_err(|e| ReportError::Junit(e.to_string()))
}
