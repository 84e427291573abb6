# Installs the pinned npm packages of the Modbus peer test (package-lock.json) into DIR, once:
# skipped while DIR/node_modules matches the lock file. Fails, never skips, when npm or the
# registry is unreachable, so a peer test that did not run cannot pass.
# cmake -DNPM=<npm> -DDIR=<dir with package.json and package-lock.json> -P npm_install.cmake
if(NOT NPM)
  message(FATAL_ERROR "npm not found: the Modbus peer test needs Node.js and npm (apt-get install npm) "
                      "to install the package modbus-serial")
endif()
file(SHA256 ${DIR}/package-lock.json lock_hash)
set(stamp ${DIR}/node_modules/.triaxcal-installed)
if(EXISTS ${stamp})
  file(READ ${stamp} installed_hash)
  if(installed_hash STREQUAL lock_hash AND EXISTS ${DIR}/node_modules/modbus-serial/package.json)
    message(STATUS "modbus-serial already installed in ${DIR}/node_modules")
    return()
  endif()
endif()
execute_process(COMMAND ${NPM} config get registry OUTPUT_VARIABLE registry OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${NPM} ci --omit=optional --no-audit --no-fund
  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "npm ci in ${DIR} failed (${rc}): the Modbus peer test cannot install modbus-serial "
                      "from ${registry}. Check network access and npm's proxy settings.\n${out}\n${err}")
endif()
file(WRITE ${stamp} ${lock_hash})
message(STATUS "installed modbus-serial into ${DIR}/node_modules")
