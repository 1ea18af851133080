find_package(benchmark REQUIRED)
ft_add_subdirectories(core scenes sim render metrics dataset model generator benchmarks)
