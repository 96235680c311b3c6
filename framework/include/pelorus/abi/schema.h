/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: message schemas described as data (ABI 1.1).
 *
 * Every message type is one C struct plus one descriptor table next to it:
 * name, version, struct size and the list of fields (name, type, offset,
 * array length, unit, meaning and frame). The host validates, serialises,
 * records, exports and carries a message from its descriptor alone, so a
 * plugin library can bring its own message types: it returns their
 * descriptors from the schema factory (PEL_SCHEMA_FACTORY_ID) and the host
 * registers them when it loads the library, before any graph is checked.
 * The built-in messages (the msg/ headers) are described by the same tables.
 *
 * Layout rules the host checks when it registers a descriptor (a library that
 * breaks one is refused, naming the library, its plugins, the schema and the
 * field):
 * - the struct starts with pel_header_t; its stamp is the field
 *   "header.stamp_ns" (PEL_FIELD_STAMP); no field covers struct_size/flags;
 * - names are [A-Za-z0-9_.]+, unique within their struct; the schema name has
 *   no '/' (the version follows it in recordings: "name/version");
 * - every field lies inside the struct (span item fields inside the item),
 *   fields do not overlap, types are pel_field_type_t values;
 * - variable-length data is a pel_span_t field (PEL_FIELD_SPAN) whose items
 *   are described by their own field list; items hold no spans or pointers.
 *
 * Descriptors are growable like every other descriptor: each starts with
 * struct_size, fields beyond it take their defaults, and an array of field
 * descriptors is stepped by its first element's struct_size (pel_field_at). */
#ifndef PELORUS_ABI_SCHEMA_H
#define PELORUS_ABI_SCHEMA_H

#include "types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum pel_field_type {
  PEL_FIELD_F64 = 1,
  PEL_FIELD_F32 = 2,
  PEL_FIELD_I64 = 3,
  PEL_FIELD_U64 = 4,
  PEL_FIELD_I32 = 5,
  PEL_FIELD_U32 = 6,
  PEL_FIELD_I16 = 7,
  PEL_FIELD_U16 = 8,
  PEL_FIELD_I8 = 9,
  PEL_FIELD_U8 = 10,
  PEL_FIELD_CHARS = 11, /* NUL-padded UTF-8 text of `count` bytes */
  PEL_FIELD_SPAN = 12   /* a pel_span_t; its items are described by item_fields */
} pel_field_type_t;

typedef struct pel_field_descriptor {
  uint32_t struct_size; /* sizeof(pel_field_descriptor_t) as the producer compiled it */
  uint32_t type;        /* pel_field_type_t */
  const char* name;     /* "north_m"; a member of a nested struct is "header.stamp_ns" */
  uint32_t offset;      /* bytes from the start of the struct (message or span item) */
  uint32_t count;       /* 0: one value; n >= 1: a fixed array of n; CHARS: bytes; SPAN: 0 */
  const char* unit;     /* SI unit ("m", "s", "rad", "m/s", "rad/s", "N", "N*m", "ns"), "" */
  const char* doc;      /* meaning and frame, e.g. "NED north of the graph origin" */
  /* PEL_FIELD_SPAN only (0 otherwise): */
  uint32_t item_size;                             /* sizeof an item (the smallest stride) */
  uint32_t item_field_count;                      /* fields of an item */
  const struct pel_field_descriptor* item_fields; /* stride item_fields->struct_size */
} pel_field_descriptor_t;

typedef struct pel_schema_descriptor {
  uint32_t struct_size; /* sizeof(pel_schema_descriptor_t) as the producer compiled it */
  uint32_t version;     /* major version of the schema, >= 1 */
  const char* name;     /* reverse-DNS, e.g. "pelorus.msg.NavState", "com.example.msg.Wave" */
  uint32_t size;        /* sizeof the message struct (it starts with pel_header_t) */
  uint32_t field_count;
  const pel_field_descriptor_t* fields; /* field_count elements, stride fields->struct_size */
  const char* doc;                      /* what the message is for, "" */
} pel_schema_descriptor_t;

/* Element `i` of a field descriptor array (the stride is the first element's struct_size). */
static inline const pel_field_descriptor_t* pel_field_at(const pel_field_descriptor_t* fields,
                                                         uint32_t i) {
  return (const pel_field_descriptor_t*)((const char*)fields + (size_t)i * fields->struct_size);
}

/* get_factory(PEL_SCHEMA_FACTORY_ID): the message types a library declares.
 * The host reads them once, right after init(); the descriptors and their
 * strings stay valid until deinit(). Declaring a built-in schema, or one that
 * another library declares, is allowed when the layouts are the same. */
#define PEL_SCHEMA_FACTORY_ID "pelorus.schema-factory/1"
typedef struct pel_schema_factory {
  uint32_t struct_size;
  uint32_t (*schema_count)(const struct pel_schema_factory* self);
  const pel_schema_descriptor_t* (*schema_descriptor)(const struct pel_schema_factory* self,
                                                      uint32_t index);
} pel_schema_factory_t;

/* Descriptor table entries: PEL_FIELD(pel_nav_state_t, north_m, PEL_FIELD_F64, "m", "NED north").
 */
#define PEL_FIELD_ENTRY_(T, member, type, count, unit, doc, item_size, n_items, items)      \
  {                                                                                         \
    (uint32_t)sizeof(pel_field_descriptor_t), (uint32_t)(type), #member,                    \
        (uint32_t)offsetof(T, member), (uint32_t)(count), unit, doc, (uint32_t)(item_size), \
        (uint32_t)(n_items), items                                                          \
  }
#define PEL_FIELD(T, member, type, unit, doc) \
  PEL_FIELD_ENTRY_(T, member, type, 0, unit, doc, 0, 0, 0)
/* A fixed array member (`double cov[16]`): the length comes from the struct. */
#define PEL_FIELD_ARRAY(T, member, type, unit, doc)                                             \
  PEL_FIELD_ENTRY_(T, member, type, sizeof(((T*)0)->member) / sizeof(((T*)0)->member[0]), unit, \
                   doc, 0, 0, 0)
#define PEL_FIELD_CHARS(T, member, doc) \
  PEL_FIELD_ENTRY_(T, member, PEL_FIELD_CHARS, sizeof(((T*)0)->member), "", doc, 0, 0, 0)
/* A pel_span_t member holding items of type Item described by the array `item_fields`. */
#define PEL_FIELD_SPAN_OF(T, member, Item, item_fields, doc)            \
  PEL_FIELD_ENTRY_(T, member, PEL_FIELD_SPAN, 0, "", doc, sizeof(Item), \
                   sizeof(item_fields) / sizeof(item_fields[0]), item_fields)
/* A span of raw bytes (no item fields; exported as its count). */
#define PEL_FIELD_BYTES(T, member, doc) \
  PEL_FIELD_ENTRY_(T, member, PEL_FIELD_SPAN, 0, "", doc, 1, 0, 0)
#define PEL_FIELD_STAMP(T) \
  PEL_FIELD(T, header.stamp_ns, PEL_FIELD_I64, "ns", "time of validity on the graph clock")
/* The schema descriptor of struct T with the field array `fields`. */
#define PEL_SCHEMA_DESCRIPTOR(T, name, version, fields, doc)                                   \
  {                                                                                            \
    (uint32_t)sizeof(pel_schema_descriptor_t), (uint32_t)(version), name, (uint32_t)sizeof(T), \
        (uint32_t)(sizeof(fields) / sizeof(fields[0])), fields, doc                            \
  }

#ifdef __cplusplus
}
#endif
#endif
