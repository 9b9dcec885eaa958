stepwise_add_test_program(test_integrators
  SOURCES
    fixed_step_driver_test.cpp
    output_cursor_test.cpp
    euler_test.cpp
    dopri5_test.cpp
    implicit_methods_test.cpp
    algebraic_multigrid_test.cpp
    sparse_rows_test.cpp
    block_rows_test.cpp
    block_cholesky_test.cpp
    method_theory_test.cpp
  LIBRARIES stepwise::integrators stepwise::systems stepwise::experiments Eigen3::Eigen)
