# ft::reports: the leaderboard files of a benchmark result (markdown, CSV, JSON, HTML) and
# what they present beyond the result: the title and the pictures of sampled trajectories, which
# link to their scenes in the split's viewer (ft::viewer's names) where one was written.
# Depends on the result types of ft::benchmarks; the benchmarks never depend on it.
ft_add_library(reports
  SOURCES
    pictures.cc
    report.cc
    leaderboard.cc
    leaderboard_html.cc
    metric_chart.cc
    point_tracking_table.cc
  PUBLIC_LIBS ft::core ft::metrics ft::benchmarks ft::dataset
  PRIVATE_LIBS ft::viewer)
