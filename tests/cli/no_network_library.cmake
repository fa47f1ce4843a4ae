# Whether PROGRAM carries a network library (MQTT, TLS, HTTP/WebSocket): among the shared libraries
# it needs (readelf -d) or, for a statically linked program such as midas (static-pie: it needs
# none), among the symbols it defines or calls (nm): mosquitto_*, OpenSSL's SSL_*, Boost.Beast's
# and Boost.Asio's. EXPECT=absent (midas) fails when one is found; EXPECT=present (midas-net, the
# control that shows the check can fail) fails when none is.
execute_process(COMMAND readelf -d ${PROGRAM} OUTPUT_VARIABLE dynamic RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "readelf -d ${PROGRAM} failed")
endif()
execute_process(COMMAND nm ${PROGRAM} COMMAND wc -l OUTPUT_VARIABLE count)
string(STRIP "${count}" count)
if(count LESS 100)
  message(FATAL_ERROR "nm ${PROGRAM} listed no symbols (stripped?): the check cannot look")
endif()
# grep does the matching: a static program's symbol table is tens of megabytes.
execute_process(COMMAND nm -C ${PROGRAM}
                COMMAND grep -m1 -E " (mosquitto_[a-z_0-9]+|SSL_CTX_new|SSL_connect|boost::beast::|boost::asio::ip::tcp)"
                OUTPUT_VARIABLE symbol)
string(STRIP "${symbol}" symbol)
set(found "")
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${dynamic}")
foreach(line IN LISTS needed)
  if(line MATCHES "ssl|crypto|mosquitto|httplib|brotli|websockets")
    list(APPEND found "${line}")
  endif()
endforeach()
if(symbol)
  list(APPEND found "symbol: ${symbol}")
endif()
if(EXPECT STREQUAL "present")
  if(NOT found)
    message(FATAL_ERROR "${PROGRAM}: no network library found, though it talks to brokers: the check is blind")
  endif()
  message(STATUS "${PROGRAM}: network libraries found as expected: ${found}")
else()
  if(found)
    message(FATAL_ERROR "${PROGRAM} carries a network library: ${found}")
  endif()
  message(STATUS "${PROGRAM}: no network library (needed: ${needed}; no network symbol)")
endif()
