// A small streaming JSON writer for the view's messages: objects, arrays,
// escaped strings and numbers with a fixed number of decimals (non-finite
// numbers become null, which JSON has no other spelling for).
#pragma once

#include <string>
#include <vector>

namespace helmsman::view {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  // A key inside an object; the next value belongs to it.
  JsonWriter& key(const std::string& k);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& value(double v, int decimals = 3);
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(bool b);
  // [x, y] with `decimals` decimals
  JsonWriter& point(double x, double y, int decimals = 2);
  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
  bool after_key_ = false;
};

std::string json_escape(const std::string& s);

}  // namespace helmsman::view
