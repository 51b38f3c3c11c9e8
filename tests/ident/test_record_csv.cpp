// Reading identification records from CSV: every bad file gives one line naming the file,
// the row (file line) and the column.
#include "data/csv.h"
#include "ident/record_csv.h"

#include <gtest/gtest.h>

using namespace piezo::ident;

namespace {

std::string loadError(const std::string& text, RecordColumns cols = {}) {
    std::string err;
    const auto d = parseRecordCsv(text, "run.csv", cols, &err);
    EXPECT_FALSE(d) << text;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    return err;
}

}  // namespace

TEST(IdentRecordCsv, ReadsNamedColumnsInAnyOrderAndIgnoresOthers) {
    std::string err;
    const auto d = parseRecordCsv(
        "# exported by the rig\n\"y\";note;u;t\n100;a;1;0.00\n100;b;2;0.01\n\n103.5;c;2;0.02\n",
        "run.csv", {}, &err);
    ASSERT_TRUE(d) << err;
    ASSERT_EQ(d->u.size(), 3);
    EXPECT_DOUBLE_EQ(d->u(1), 2.0);
    EXPECT_DOUBLE_EQ(d->y(2), 103.5);
    EXPECT_NEAR(d->ts, 0.01, 1e-15);
}

TEST(IdentRecordCsv, SampleTimeOptionReplacesTheTimeColumn) {
    RecordColumns c;
    c.ts = 0.01;
    c.u = "dac";
    c.y = "counts";
    std::string err;
    const auto d = parseRecordCsv("dac,counts\n1,2\n3,4\n", "run.csv", c, &err);
    ASSERT_TRUE(d) << err;
    EXPECT_DOUBLE_EQ(d->ts, 0.01);
    EXPECT_NE(loadError("dac,counts\n1,2\n3,4\n", RecordColumns{"t", "dac", "counts", {}})
                  .find("no column 't'"),
              std::string::npos);
}

TEST(IdentRecordCsv, BadFilesNameRowAndColumn) {
    EXPECT_EQ(loadError("t,u\n0,1\n0.01,2\n"),
              "run.csv:1: no column 'y' (nor 'counts') in the header (columns: t, u)");
    EXPECT_EQ(loadError("t,u,y\n0,1,2\n0.01,abc,2\n"),
              "run.csv:3: column 'u' (2nd): 'abc' is not a number");
    EXPECT_EQ(loadError("t,u,y\n0,1,2\n0.01,1,nan\n"),
              "run.csv:3: column 'y' (3rd): 'nan' is not finite (NaN or Inf)");
    EXPECT_EQ(loadError("t,u,y\n0,1,2\n0.01,1,-inf\n"),
              "run.csv:3: column 'y' (3rd): '-inf' is not finite (NaN or Inf)");
    EXPECT_EQ(loadError("t,u,y\n0,1,2\n0.01,1\n"),
              "run.csv:3: column 'y' (3rd): the row has only 2 cells");
    EXPECT_EQ(loadError("t,u,y\n0,1,2\n0.01,1,2\n0.01,1,2\n"),
              "run.csv:4: column 't': time 0.01 is not after the previous row's 0.01 (time "
              "must increase)");
    EXPECT_NE(loadError("t,u,y\n0,1,2\n0.01,1,2\n0.03,1,2\n0.04,1,2\n")
                  .find("run.csv:4: column 't': step 0.02 s differs"),
              std::string::npos);
    EXPECT_EQ(loadError("t,u,y\n0,1,2\n"), "run.csv: 1 data rows; at least 2 are needed");
    EXPECT_NE(loadError("").find("empty"), std::string::npos);
    std::string err;
    EXPECT_FALSE(loadRecordCsv("/nonexistent/run.csv", {}, &err));
    EXPECT_NE(err.find("/nonexistent/run.csv: cannot be read"), std::string::npos) << err;
}

TEST(IdentRecordCsv, CheckSamplingNamesTheFirstStepOffTheMedian) {
    // The reader's check, shared with the online model: the median step is the reference,
    // so one long step is blamed where it is; the mean step is the sample time.
    const SamplingCheck even = checkSampling({0.0, 0.01, 0.02, 0.0301, 0.04});
    EXPECT_TRUE(even.even());
    EXPECT_NEAR(even.ts, 0.01, 1e-15);
    const SamplingCheck gap = checkSampling({0.0, 0.01, 0.02, 0.04, 0.05, 0.06});
    EXPECT_FALSE(gap.even());
    EXPECT_EQ(gap.firstUneven, 3u);
    EXPECT_NEAR(gap.medianStep, 0.01, 1e-15);
    // One step 1.2 % long is refused, 0.8 % is not.
    EXPECT_EQ(checkSampling({0.0, 0.01, 0.02012, 0.03012, 0.04012}).firstUneven, 2u);
    EXPECT_TRUE(checkSampling({0.0, 0.01, 0.02008, 0.03008, 0.04008}).even());
}
