# ft::metrics: the evaluation metrics of METRICS.md, one metric per file. Depends on Eigen
# only (no core/, sim/, render/ or model/); threads come from the standard library.
ft_add_library(metrics
  SOURCES
    track_set.cc
    parallel_for.cc
    frechet_distance.cc
    fvmd_features.cc
    fvmd.cc
    pairwise_mse.cc
    best_of_k.cc
    mse_min.cc
    mse_mean.cc
    mse_meant.cc
    kappa.cc
    lrtl.cc
    metric_suite.cc
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS Threads::Threads)
