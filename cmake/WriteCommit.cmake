# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Writes OUT, a C++ file defining dtf::core::programCommit(): the git commit the program is built from,
# with "-dirty" when tracked files differ from it, or "unknown" outside a git checkout. Run at every build
# (core/CMakeLists.txt), it rewrites OUT only when the text changes, so an unchanged tree rebuilds nothing.
execute_process(COMMAND git -C "${SOURCE}" rev-parse HEAD OUTPUT_VARIABLE commit RESULT_VARIABLE failed
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
else()
  execute_process(COMMAND git -C "${SOURCE}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    string(APPEND commit "-dirty")
  endif()
endif()
set(text "// Written by cmake/WriteCommit.cmake at build time.\n#include \"core/Version.h\"\n\nnamespace dtf::core {\n\nstd::string_view programCommit() {\n    return \"${commit}\";\n}\n\n} // namespace dtf::core\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
