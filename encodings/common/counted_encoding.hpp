#pragma once

// What every encoding holds: the task, the solver it adds to, its options, and the count of the
// variables and assertions it has made (printed per horizon).

#include <z3++.h>

#include <string>

#include "dartplan/encodings/encoding.hpp"

namespace dartplan::encodings {

class CountedEncoding : public Encoding {
 public:
  EncodingSize size() const override { return size_; }

 protected:
  CountedEncoding(const ground::GroundTask& task, z3::context& context, z3::solver& solver, const EncodingOptions& options)
      : task_(task), context_(context), solver_(solver), options_(options) {}

  z3::expr new_bool(const std::string& name) {
    ++size_.bool_vars;
    return context_.bool_const(name.c_str());
  }
  z3::expr new_int(const std::string& name) {
    ++size_.int_vars;
    return context_.int_const(name.c_str());
  }
  void add(const z3::expr& assertion) {
    ++size_.assertions;
    solver_.add(assertion);
  }

  const ground::GroundTask& task_;
  z3::context& context_;
  z3::solver& solver_;
  EncodingOptions options_;
  EncodingSize size_;
};

}  // namespace dartplan::encodings
