/* A QEMU TCG plugin that counts the guest instructions a program executes, for
 * scripts/cross-aarch64.sh: the emulated time of a program says little about a board, its
 * instruction count is exact and the same on every host.
 *
 *   gcc -shared -fPIC -O2 -o libinsn_count.so scripts/qemu_insn_count.c
 *   qemu-aarch64 -plugin ./libinsn_count.so -d plugin -D count.txt PROGRAM ...
 *
 * count.txt then holds "insns: N". Counted per translation block as it starts (an inline add
 * of the block's instruction count), so a block left early by a fault would count in full;
 * in user mode only a signal does that. The counter is one plain integer: exact for
 * single-threaded programs (bench_predict and `wavedir predict` run on one thread).
 *
 * Debian ships QEMU with plugin support (the dynamic qemu-user) but not its qemu-plugin.h, so
 * the few declarations of the plugin API it uses (version 1, which Debian 12's QEMU 7.2 takes)
 * are written here. Checked on a loop of known length: each further iteration of a 6-instruction
 * loop body adds 6. */
#include <inttypes.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* not read */
struct qemu_plugin_tb;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void *userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb *tb, enum qemu_plugin_op op, void *ptr,
                                              uint64_t imm);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void *userdata);
void qemu_plugin_outs(const char *string);

#define EXPORT __attribute__((visibility("default")))

EXPORT int qemu_plugin_version = 1;

static uint64_t executed;

/* At translation: every later execution of this block adds its instruction count. */
static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb) {
  (void)id;
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &executed, qemu_plugin_tb_n_insns(tb));
}

static void on_exit(qemu_plugin_id_t id, void *userdata) {
  (void)id;
  (void)userdata;
  char line[64];
  snprintf(line, sizeof line, "insns: %" PRIu64 "\n", executed);
  qemu_plugin_outs(line);
}

EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv) {
  (void)info;
  (void)argc;
  (void)argv;
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_exit, NULL);
  return 0;
}
