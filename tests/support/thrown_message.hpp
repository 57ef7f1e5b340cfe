#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <typeinfo>

namespace srps::test {

// The message of the `Exception` that `call()` throws, for the test to match what it must say.
// Throwing nothing, or an exception of another type, is a test failure (with its message), and
// the result is then empty, so that assertions on the text fail too.
template <typename Exception, typename Call>
std::string thrownMessage(Call&& call) {
  try {
    call();
  } catch (const Exception& error) {
    return error.what();
  } catch (const std::exception& other) {
    ADD_FAILURE() << "expected " << typeid(Exception).name()
                  << ", got another exception: " << other.what();
    return "";
  }
  ADD_FAILURE() << "expected " << typeid(Exception).name() << ", nothing was thrown";
  return "";
}

}  // namespace srps::test
