/*
 * The interface between the generated wrappers (C) and the shim's runtime.
 * A wrapper asks SPY_FAST: when the command is neither printed, counted nor
 * checked it calls the real function and nothing else. Otherwise it packs its
 * arguments into spy_arg values and brackets the real call with spy_begin and
 * spy_end, which format, check errors, time and write.
 */
#ifndef SPY_RUNTIME_H
#define SPY_RUNTIME_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SPY_EXPORT __attribute__((visibility("default")))
#define SPY_HIDDEN __attribute__((visibility("hidden")))

typedef union spy_arg {
  uint64_t u;
  int64_t i;
  double d;
} spy_arg;

/* How a value prints. */
enum spy_kind {
  SPY_K_VOID,
  SPY_K_INT,       /* signed decimal */
  SPY_K_UINT,      /* unsigned decimal */
  SPY_K_HEX,       /* unsigned hexadecimal: XIDs and unknown scalars */
  SPY_K_FLOAT,
  SPY_K_DOUBLE,
  SPY_K_BOOL,      /* GL_TRUE / GL_FALSE (EGL_, True/False by namespace) */
  SPY_K_ENUM,      /* name in the parameter's group, else hex marked invalid */
  SPY_K_ENUM_SOFT, /* an integer that may be an enum: name if one matches, else decimal */
  SPY_K_BITMASK,   /* A | B | 0x..., by the group's members */
  SPY_K_STRING,    /* const char *: quoted, truncated */
  SPY_K_STRINGS,   /* const char *const *: aux = index of the count parameter */
  SPY_K_POINTER
};

enum spy_namespace { SPY_NS_GL, SPY_NS_GLX, SPY_NS_EGL, SPY_NS_OSMESA };
enum spy_command_flag { SPY_F_BEGIN = 1, SPY_F_END = 2, SPY_F_FRAME = 4, SPY_F_NO_ERROR_CHECK = 8 };

struct spy_param {
  unsigned char kind;
  unsigned char aux;
  unsigned short group; /* into spy_groups, 0xFFFF: none */
};

struct spy_command {
  const char *name;
  unsigned char nparams;
  const struct spy_param *params;
  struct spy_param result;
  unsigned char ns;    /* enum spy_namespace */
  unsigned char flags; /* enum spy_command_flag */
  const char *const *param_names; /* gl.xml's, for the debugger's conditions */
  int alias;           /* the command gl.xml says this one aliases, -1: none */
};

struct spy_enum {
  uint32_t value;
  const char *name;
};

struct spy_group {
  const char *name;
  unsigned first, count; /* into spy_enum_entries, sorted by value */
  unsigned char bitmask;
};

/* generated */
extern const struct spy_command spy_commands[]; /* sorted by name */
extern const unsigned spy_command_count;
extern void *spy_real[];          /* the real functions, resolved lazily */
extern unsigned char spy_state[]; /* per command: enum spy_state_bit, 0 = pass through */
extern void *const spy_wrapper_address[];
extern const struct spy_enum spy_enum_entries[];
extern const struct spy_group spy_groups[];
extern const unsigned spy_group_count;
extern const struct spy_enum spy_gl_enums[]; /* every GL enum, sorted by value */
extern const unsigned spy_gl_enum_count;

/* SPY_S_DEPTH: neither printed nor counted, but seen, so that the calls a
   library makes inside it are known as the library's (with --filter). */
enum spy_state_bit { SPY_S_PRINT = 1, SPY_S_STATS = 2, SPY_S_ERRORS = 4, SPY_S_BREAK = 8, SPY_S_DEPTH = 16,
                     SPY_S_COUNT = 64 /* numbered, for --dump-state-at */,
                     SPY_S_UI = 128 /* --ui: the debugger looks at it (a breakpoint, a step, a pause) */ };
/* A call's state when an object that exports spyglass_gl_interposer made it (glremote):
 * not the program's call at all, not even seen (the thread is not counted as the program's). */
#define SPY_S_UNTRACED 32

/* One state glGet answers (registry/gl_state.xml): how it is asked and printed, how many
   values it has (`count`, or (0) the value of spy_states[count_state]) and, where it is
   indexed, for how many indices glGet*i_v answers it (the value of spy_states[index_state],
   or index_count); `plain` is 0 where glGet*v without an index refuses it. */
enum spy_state_type {
  SPY_STATE_BOOL, SPY_STATE_INT, SPY_STATE_ENUM, SPY_STATE_BITMASK, SPY_STATE_NAME, SPY_STATE_INT64, SPY_STATE_FLOAT
};
struct spy_state_entry {
  const char *name;
  uint32_t pname;
  unsigned char type;  /* enum spy_state_type */
  unsigned char count;
  short count_state;
  short index_state;   /* -1: not indexed by a state */
  short index_count;   /* its fixed number of indices (0: none) */
  unsigned char plain; /* asked with glGet*v too */
  const char *table;   /* the specification's table it belongs to */
};
extern const struct spy_state_entry spy_states[]; /* generated: spy_states.c */
extern const unsigned spy_state_count;

/* What spy_begin leaves for spy_end. */
struct spy_call {
  unsigned command;
  const spy_arg *args;
  uint64_t start_ticks;
  int line;           /* its line among the thread's pending lines, -1: none */
  unsigned char state;  /* what is done for this call: spy_state, less what nesting rules out */
  unsigned char nested; /* made by a GL library inside another traced call */
};

SPY_HIDDEN void *spy_resolve(unsigned command);
/* caller: the wrapper's return address, which tells the program's calls from
   those a GL library makes while inside another traced call. */
SPY_HIDDEN void spy_begin(struct spy_call *call, unsigned command, const spy_arg *args, const void *caller);
SPY_HIDDEN void spy_end(struct spy_call *call, const spy_arg *result);

/* Hand-written wrappers (special.cpp), exported under the real names by
   aliases; the table points at them through these hidden names. */
SPY_HIDDEN unsigned int spy_wrapper_glGetError(void);
SPY_HIDDEN void (*spy_wrapper_glXGetProcAddress(const unsigned char *name))(void);
SPY_HIDDEN void (*spy_wrapper_glXGetProcAddressARB(const unsigned char *name))(void);
SPY_HIDDEN void (*spy_wrapper_eglGetProcAddress(const char *name))(void);
SPY_HIDDEN void (*spy_wrapper_OSMesaGetProcAddress(const char *name))(void);

#define SPY_REAL(i) (spy_real[i] ? spy_real[i] : spy_resolve(i))
#define SPY_FAST(i) (__builtin_expect(spy_state[i] == 0, 1))
#define SPY_CALLER() __builtin_extract_return_addr(__builtin_return_address(0))

#ifdef __cplusplus
}
#endif
#endif
