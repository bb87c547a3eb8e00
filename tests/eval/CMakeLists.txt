if(TARGET walkvio_io)
  walkvio_add_test(test_eval
    SOURCES
      test_rpg_reference.cpp
      test_association.cpp
      test_alignment.cpp
      test_statistics.cpp
      test_relative_error.cpp
      test_repeated_stamps.cpp
    DEPS walkvio::eval walkvio::io)
endif()
