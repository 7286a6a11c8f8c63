tsm_add_test(report_analysis_test analysis_test.cc tsm::app)
tsm_add_test(report_gnuplot_test gnuplot_test.cc tsm::app)
tsm_add_test(report_paper_report_test paper_report_test.cc tsm::app)
tsm_add_test(report_committed_robust_report_test committed_robust_report_test.cc tsm::app)
