#ifndef C_API_PROBE_H
#define C_API_PROBE_H
#ifdef __cplusplus
extern "C" {
#endif
struct probe_result {
  int status, platform, has_gen_buffers, version_2_0, arb_vbo, supported, buffer;
};
int probe_header_is_ours(void);
const char *probe_library_path(void);
int probe_osmesa_init(struct probe_result *out);
#ifdef __cplusplus
}
#endif
#endif
