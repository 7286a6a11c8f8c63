#pragma once
// The study behind reports/yu2005 (tsm/study/paper_study.h) runs for seconds:
// once per test executable, shared by the study's tests and the report's.
#include "tsm/study/paper_study.h"

namespace tsm::test {

inline const PaperStudy& PaperStudyOnce() {
  static const PaperStudy study = RunPaperStudy(LoadPaperProblems("problems"));
  return study;
}

}  // namespace tsm::test
