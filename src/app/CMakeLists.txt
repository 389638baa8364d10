# The commands: the command line, render, bench, explain and devices, and the
# images they write. The demo's options are declared here (demo_command.h);
# demo/ runs it.
illum_layer(illum_app
  SOURCES bench.cpp cli.cpp cli_support.cpp commands.cpp explain.cpp explain_row.cpp explain_text.cpp
          image_output.cpp
  LINKS illum_gpu illum_reference CLI11::CLI11)
