// libFuzzer target: the MCAP reader (strict and recovery mode) and the
// deserialisation of every message whose schema the host knows, as
// `pelorus export` and `play:` do. Must never crash or read out of bounds.
#include <cstdint>
#include <string>
#include <vector>

#include "mcap.hpp"
#include "schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pelorus::host;
  for (bool recover : {false, true}) {
    McapReader r;
    r.open_memory(std::vector<uint8_t>(data, data + size));
    r.set_recover(recover);
    std::string err;
    r.for_each(
        [&](const McapMessage& m) {
          auto ch = r.channels().find(m.channel);
          if (ch == r.channels().end()) return;
          auto sc = r.schemas().find(ch->second.schema_id);
          if (sc == r.schemas().end()) return;
          std::string name = sc->second.name.substr(0, sc->second.name.rfind('/'));
          const Schema* s = find_schema(name);
          if (!s) return;
          MessageBuffer buf;
          std::string e;
          deserialise(*s, m.data, m.size, buf, &e);
        },
        &err);
  }
  return 0;
}
