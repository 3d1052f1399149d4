/*
 * pair_host: a minimal FMI co-simulation master in plain C99, used by
 * tests/test_windows.py to run the packaged FMUs' binaries for real: built
 * natively with gcc (loads the x86_64-linux .so) and with
 * x86_64-w64-mingw32-gcc (loads the x86_64-windows .dll, runs under wine).
 *
 * It couples BlindGraspController and HandObjectPlant with the call sequence
 * of the project's masters:
 *   FMI 3.0 (python/blindgrasp_cosim/cosim.py): controller instantiated with
 *     eventModeUsed, so is the plant (its CAN terminal has clocks: after
 *     fmi3ExitInitializationMode it goes to Step Mode); Initialization Mode;
 *     then per tick k:
 *     [fmi3EnterEventMode (not at k = 0)], fmi3SetClock(joints_clock,
 *     contacts_clock), set q, n_g, p_fc, contact_valid, get tau,
 *     fmi3UpdateDiscreteStates until settled, fmi3EnterStepMode, record,
 *     set tau on the plant, fmi3DoStep plant, then controller; the last tick
 *     (k = N) is computed and recorded but not stepped over.
 *   FMI 2.0 (tests/fmi2_pair.py, order gauss-seidel): both in Initialization
 *     Mode, the plant's feedback outputs set on the controller, both leave it;
 *     per tick k < N: record the plant's outputs, set them on the controller,
 *     fmi2DoStep controller, record its outputs, set tau on the plant,
 *     fmi2DoStep plant.
 *
 * Everything model-specific (library paths, tokens, value references,
 * parameters) comes from a configuration file the test writes from the FMUs'
 * modelDescription.xml. One directive per line, tokens separated by blanks:
 *   fmi 3|2
 *   lib      controller|plant PATH          (rest of the line is the path)
 *   token    controller|plant TOKEN
 *   resource controller|plant URI_OR_PATH   (optional)
 *   period   SECONDS                        (T_s, checked against sample_vr)
 *   sample_vr VR                            (controller's sample_period)
 *   steps    N
 *   loads    K        (optional: load, instantiate, free, unload K times first)
 *   clock    VR                             (FMI 3.0: a controller clock)
 *   param    controller|plant f64|bool|int|string VR VALUE
 *   couple   f64|bool NVR NVALUES VR... VR...  (plant outputs, controller inputs)
 *   tau      NVR NVALUES VR... VR...           (controller output, plant input)
 *   record   controller|plant f64|bool NVR NVALUES VR...
 * FMI 3.0 takes one VR per array variable (NVALUES = its total size); FMI 2.0
 * one VR per scalar (NVR = NVALUES).
 *
 * Output (binary-safe text, same bytes on every platform): one line per
 * recorded tick, "k t v0 v1 ...", every number the 16 hex digits of its IEEE
 * 754 bits (booleans as 0.0 or 1.0), written by this file, not by printf, so
 * the C runtime's formatting cannot differ between the builds.
 *
 * With "loads K", before the run: one line on stdout, "loads K memory_before
 * memory_after tls_before tls_after heap_before heap_after" around K load
 * cycles (memory: resident set on Linux, private bytes on Windows; heap:
 * glibc's heap in use, 0 elsewhere).
 *
 * Exit status: 0 on success, 1 with a message on stderr otherwise.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
#include <stdbool.h>

#ifdef _WIN32
#include <windows.h>
#include <psapi.h>
/* private bytes of this process (wine and Windows alike) */
static size_t memory_bytes(void) {
    PROCESS_MEMORY_COUNTERS c;
    c.cb = sizeof c;
    return GetProcessMemoryInfo(GetCurrentProcess(), &c, sizeof c) ? (size_t)c.PagefileUsage : 0;
}
/* the lowest free TLS index: grows by the indexes a load leaves allocated */
static unsigned long tls_probe(void) {
    DWORD i = TlsAlloc();
    if (i != TLS_OUT_OF_INDEXES) TlsFree(i);
    return (unsigned long)i;
}
static size_t heap_bytes(void) { return 0; }
typedef HMODULE lib_handle;
typedef void (*any_fn)(void);
static lib_handle lib_open(const char *path) { return LoadLibraryA(path); }
static any_fn lib_sym(lib_handle h, const char *name) { return (any_fn)GetProcAddress(h, name); }
static int lib_close(lib_handle h) { return FreeLibrary(h) ? 0 : 1; }
static const char *lib_error(void) {
    static char buf[64];
    snprintf(buf, sizeof buf, "Windows error %lu", (unsigned long)GetLastError());
    return buf;
}
#else
#include <dlfcn.h>
/* resident set of this process (pages of /proc/self/statm x 4096) */
static size_t memory_bytes(void) {
    unsigned long size = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f) return 0;
    if (fscanf(f, "%lu %lu", &size, &resident) != 2) resident = 0;
    fclose(f);
    return (size_t)resident * 4096u;
}
static unsigned long tls_probe(void) { return 0; }
#if defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 33)
#include <malloc.h>
/* the C heap in use (glibc): unlike the resident set, not inflated by an
 * emulator's code cache (qemu-user translates every load's code anew) */
static size_t heap_bytes(void) {
    struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}
#else
static size_t heap_bytes(void) { return 0; }
#endif
typedef void *lib_handle;
typedef void (*any_fn)(void);
static lib_handle lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
/* POSIX: a dlsym result may be converted to a function pointer (copied, as
 * ISO C has no cast between object and function pointers) */
static any_fn lib_sym(lib_handle h, const char *name) {
    void *p = dlsym(h, name);
    any_fn f;
    memcpy(&f, &p, sizeof f);
    return f;
}
static int lib_close(lib_handle h) { return dlclose(h); }
static const char *lib_error(void) {
    const char *e = dlerror();
    return e ? e : "unknown error";
}
#endif

static void die(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fputs("pair_host: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(1);
}

/* ---- the few FMI types this host needs (declared here, after the standard's
 * function signatures; no header of the standard is used) ------------------ */
typedef uint32_t vr_t;
typedef int fmi_status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal */

/* FMI 3.0 */
typedef void *(*f3_instantiate_cs)(const char *, const char *, const char *, bool, bool, bool, bool,
                                   const vr_t *, size_t, void *,
                                   void (*)(void *, fmi_status, const char *, const char *),
                                   void *);
typedef fmi_status (*f3_enter_init)(void *, bool, double, double, bool, double);
typedef fmi_status (*f3_inst)(void *);
typedef void (*f3_free)(void *);
typedef fmi_status (*f3_set_clock)(void *, const vr_t *, size_t, const bool *);
typedef fmi_status (*f3_update)(void *, bool *, bool *, bool *, bool *, bool *, double *);
typedef fmi_status (*f3_do_step)(void *, double, double, bool, bool *, bool *, bool *, double *);
typedef fmi_status (*f3_get_f64)(void *, const vr_t *, size_t, double *, size_t);
typedef fmi_status (*f3_set_f64)(void *, const vr_t *, size_t, const double *, size_t);
typedef fmi_status (*f3_get_bool)(void *, const vr_t *, size_t, bool *, size_t);
typedef fmi_status (*f3_set_bool)(void *, const vr_t *, size_t, const bool *, size_t);
typedef fmi_status (*f3_set_i64)(void *, const vr_t *, size_t, const int64_t *, size_t);
typedef fmi_status (*f3_set_str)(void *, const vr_t *, size_t, const char *const *, size_t);

/* FMI 2.0 */
typedef struct {
    void (*logger)(void *, const char *, fmi_status, const char *, const char *, ...);
    void *(*allocate_memory)(size_t, size_t);
    void (*free_memory)(void *);
    void (*step_finished)(void *, fmi_status);
    void *component_environment;
} f2_callbacks;
typedef void *(*f2_instantiate)(const char *, int, const char *, const char *, const f2_callbacks *,
                                int, int);
typedef fmi_status (*f2_setup)(void *, int, double, double, int, double);
typedef fmi_status (*f2_inst)(void *);
typedef void (*f2_free)(void *);
typedef fmi_status (*f2_do_step)(void *, double, double, int);
typedef fmi_status (*f2_get_real)(void *, const vr_t *, size_t, double *);
typedef fmi_status (*f2_set_real)(void *, const vr_t *, size_t, const double *);
typedef fmi_status (*f2_get_bool)(void *, const vr_t *, size_t, int *);
typedef fmi_status (*f2_set_bool)(void *, const vr_t *, size_t, const int *);
typedef fmi_status (*f2_set_int)(void *, const vr_t *, size_t, const int *);
typedef fmi_status (*f2_set_str)(void *, const vr_t *, size_t, const char *const *);

/* ---- configuration --------------------------------------------------------- */
enum { CTL = 0, PLANT = 1 };
enum { T_F64 = 0, T_BOOL = 1, T_INT = 2, T_STR = 3 };
#define MAX_VR 64
#define MAX_ITEMS 32
#define MAX_VALUES 256

typedef struct {
    int side, type;
    size_t nvr, nvalues;
    vr_t vr[MAX_VR];
    vr_t vr2[MAX_VR]; /* couple/tau: the other FMU's references */
    char text[512];   /* param value */
} item;

typedef struct {
    int fmi;
    char lib[2][1024], token[2][256], resource[2][1024];
    double period;
    int has_sample_vr;
    vr_t sample_vr;
    long steps, loads;
    vr_t clocks[8];
    size_t nclocks;
    item params[MAX_ITEMS], couples[MAX_ITEMS], records[MAX_ITEMS], tau;
    size_t nparams, ncouples, nrecords;
    int has_tau;
} config;

static int side_of(const char *s) {
    if (strcmp(s, "controller") == 0) return CTL;
    if (strcmp(s, "plant") == 0) return PLANT;
    die("config: unknown side '%s'", s);
    return -1;
}

static int type_of(const char *s) {
    if (strcmp(s, "f64") == 0) return T_F64;
    if (strcmp(s, "bool") == 0) return T_BOOL;
    if (strcmp(s, "int") == 0) return T_INT;
    if (strcmp(s, "string") == 0) return T_STR;
    die("config: unknown type '%s'", s);
    return -1;
}

/* tokenizer over one line */
static char *next_tok(char **p) {
    char *s = *p;
    while (*s == ' ' || *s == '\t') s++;
    if (!*s) return NULL;
    char *e = s;
    while (*e && *e != ' ' && *e != '\t') e++;
    if (*e) *e++ = '\0';
    *p = e;
    return s;
}

static char *need_tok(char **p, int line) {
    char *t = next_tok(p);
    if (!t) die("config line %d: too few fields", line);
    return t;
}

static char *rest_of_line(char **p, int line) {
    char *s = *p;
    while (*s == ' ' || *s == '\t') s++;
    if (!*s) die("config line %d: value missing", line);
    *p = s + strlen(s);
    return s;
}

static unsigned long parse_ulong(const char *s, int line) {
    char *end;
    unsigned long v = strtoul(s, &end, 10);
    if (*s == '\0' || *end != '\0') die("config line %d: '%s' is not an integer", line, s);
    return v;
}

static double parse_double(const char *s, int line) {
    char *end;
    double v = strtod(s, &end);
    if (*s == '\0' || *end != '\0') die("config line %d: '%s' is not a number", line, s);
    return v;
}

static void parse_vrs(char **p, int line, item *it, vr_t *dst) {
    for (size_t i = 0; i < it->nvr; i++) dst[i] = (vr_t)parse_ulong(need_tok(p, line), line);
}

static void parse_counts(char **p, int line, item *it) {
    it->nvr = parse_ulong(need_tok(p, line), line);
    it->nvalues = parse_ulong(need_tok(p, line), line);
    if (it->nvr == 0 || it->nvr > MAX_VR || it->nvalues > MAX_VALUES || it->nvalues < it->nvr)
        die("config line %d: bad counts %zu %zu", line, it->nvr, it->nvalues);
}

static void read_config(const char *path, config *c) {
    FILE *f = fopen(path, "rb");
    if (!f) die("cannot open config %s", path);
    memset(c, 0, sizeof *c);
    char buf[4096];
    int line = 0;
    while (fgets(buf, sizeof buf, f)) {
        line++;
        size_t n = strlen(buf);
        while (n && (buf[n - 1] == '\n' || buf[n - 1] == '\r')) buf[--n] = '\0';
        char *p = buf;
        char *key = next_tok(&p);
        if (!key || key[0] == '#') continue;
        if (strcmp(key, "fmi") == 0) {
            c->fmi = (int)parse_ulong(need_tok(&p, line), line);
        } else if (strcmp(key, "lib") == 0 || strcmp(key, "token") == 0 ||
                   strcmp(key, "resource") == 0) {
            int s = side_of(need_tok(&p, line));
            char *v = rest_of_line(&p, line);
            char *dst = key[0] == 'l' ? c->lib[s] : key[0] == 't' ? c->token[s] : c->resource[s];
            size_t cap = key[0] == 't' ? sizeof c->token[0] : sizeof c->lib[0];
            if (strlen(v) >= cap) die("config line %d: value too long", line);
            strcpy(dst, v);
        } else if (strcmp(key, "period") == 0) {
            c->period = parse_double(need_tok(&p, line), line);
        } else if (strcmp(key, "sample_vr") == 0) {
            c->sample_vr = (vr_t)parse_ulong(need_tok(&p, line), line);
            c->has_sample_vr = 1;
        } else if (strcmp(key, "steps") == 0) {
            c->steps = (long)parse_ulong(need_tok(&p, line), line);
        } else if (strcmp(key, "loads") == 0) {
            c->loads = (long)parse_ulong(need_tok(&p, line), line);
        } else if (strcmp(key, "clock") == 0) {
            if (c->nclocks >= 8) die("config line %d: too many clocks", line);
            c->clocks[c->nclocks++] = (vr_t)parse_ulong(need_tok(&p, line), line);
        } else if (strcmp(key, "param") == 0) {
            if (c->nparams >= MAX_ITEMS) die("config line %d: too many params", line);
            item *it = &c->params[c->nparams++];
            it->side = side_of(need_tok(&p, line));
            it->type = type_of(need_tok(&p, line));
            it->nvr = it->nvalues = 1;
            it->vr[0] = (vr_t)parse_ulong(need_tok(&p, line), line);
            char *v = rest_of_line(&p, line);
            if (strlen(v) >= sizeof it->text) die("config line %d: value too long", line);
            strcpy(it->text, v);
        } else if (strcmp(key, "couple") == 0) {
            if (c->ncouples >= MAX_ITEMS) die("config line %d: too many couples", line);
            item *it = &c->couples[c->ncouples++];
            it->type = type_of(need_tok(&p, line));
            parse_counts(&p, line, it);
            parse_vrs(&p, line, it, it->vr);  /* plant outputs */
            parse_vrs(&p, line, it, it->vr2); /* controller inputs */
        } else if (strcmp(key, "tau") == 0) {
            item *it = &c->tau;
            it->type = T_F64;
            parse_counts(&p, line, it);
            parse_vrs(&p, line, it, it->vr);  /* controller output */
            parse_vrs(&p, line, it, it->vr2); /* plant input */
            c->has_tau = 1;
        } else if (strcmp(key, "record") == 0) {
            if (c->nrecords >= MAX_ITEMS) die("config line %d: too many records", line);
            item *it = &c->records[c->nrecords++];
            it->side = side_of(need_tok(&p, line));
            it->type = type_of(need_tok(&p, line));
            if (it->type != T_F64 && it->type != T_BOOL)
                die("config line %d: only f64 and bool are recorded", line);
            parse_counts(&p, line, it);
            parse_vrs(&p, line, it, it->vr);
        } else {
            die("config line %d: unknown directive '%s'", line, key);
        }
        if (next_tok(&p)) die("config line %d: extra fields", line);
    }
    fclose(f);
    if (c->fmi != 2 && c->fmi != 3) die("config: fmi must be 2 or 3");
    if (!c->lib[CTL][0] || !c->lib[PLANT][0]) die("config: both libs are needed");
    if (!(c->period > 0) || c->steps <= 0 || !c->has_tau || c->ncouples == 0)
        die("config: period, steps, tau and couple are needed");
}

/* ---- output ------------------------------------------------------------------ */
static void put_hex(FILE *out, double x) {
    static const char digits[] = "0123456789abcdef";
    uint64_t bits;
    char s[17];
    memcpy(&bits, &x, sizeof bits);
    for (int i = 15; i >= 0; i--) {
        s[i] = digits[bits & 0xf];
        bits >>= 4;
    }
    s[16] = '\0';
    fputc(' ', out);
    fputs(s, out);
}

static void put_long(FILE *out, long k) {
    char s[24];
    int n = 0;
    if (k == 0) s[n++] = '0';
    while (k > 0) {
        s[n++] = (char)('0' + k % 10);
        k /= 10;
    }
    while (n) fputc(s[--n], out);
}

/* ---- loading ------------------------------------------------------------------- */
static any_fn need_sym(lib_handle h, const char *name) {
    any_fn p = lib_sym(h, name);
    if (!p) die("symbol %s not found: %s", name, lib_error());
    return p;
}

static void logger3(void *env, fmi_status status, const char *category, const char *message) {
    fprintf(stderr, "[%s %d %s] %s\n", env ? (const char *)env : "?", status,
            category ? category : "", message ? message : "");
}

static void logger2(void *env, const char *name, fmi_status status, const char *category,
                 const char *message, ...) {
    (void)env;
    /* the message may hold printf directives; the layer passes plain text */
    fprintf(stderr, "[%s %d %s] %s\n", name ? name : "?", status, category ? category : "",
            message ? message : "");
}

static void check(fmi_status s, const char *what) {
    if (s > 1) die("%s returned status %d", what, s);
}

static const char *side_name[2] = {"controller", "plant"};

/* ---- FMI 3.0 ----------------------------------------------------------------------- */
typedef struct {
    lib_handle lib;
    void *inst;
    f3_instantiate_cs instantiate;
    f3_enter_init enter_init;
    f3_inst exit_init, enter_event, enter_step, terminate;
    f3_free free_instance;
    f3_set_clock set_clock;
    f3_update update;
    f3_do_step do_step;
    f3_get_f64 get_f64;
    f3_set_f64 set_f64;
    f3_get_bool get_bool;
    f3_set_bool set_bool;
    f3_set_i64 set_i64;
    f3_set_str set_str;
} fmu3;

static void load3(fmu3 *m, const char *path) {
    m->lib = lib_open(path);
    if (!m->lib) die("cannot load %s: %s", path, lib_error());
    m->instantiate = (f3_instantiate_cs)need_sym(m->lib, "fmi3InstantiateCoSimulation");
    m->enter_init = (f3_enter_init)need_sym(m->lib, "fmi3EnterInitializationMode");
    m->exit_init = (f3_inst)need_sym(m->lib, "fmi3ExitInitializationMode");
    m->enter_event = (f3_inst)need_sym(m->lib, "fmi3EnterEventMode");
    m->enter_step = (f3_inst)need_sym(m->lib, "fmi3EnterStepMode");
    m->terminate = (f3_inst)need_sym(m->lib, "fmi3Terminate");
    m->free_instance = (f3_free)need_sym(m->lib, "fmi3FreeInstance");
    m->set_clock = (f3_set_clock)need_sym(m->lib, "fmi3SetClock");
    m->update = (f3_update)need_sym(m->lib, "fmi3UpdateDiscreteStates");
    m->do_step = (f3_do_step)need_sym(m->lib, "fmi3DoStep");
    m->get_f64 = (f3_get_f64)need_sym(m->lib, "fmi3GetFloat64");
    m->set_f64 = (f3_set_f64)need_sym(m->lib, "fmi3SetFloat64");
    m->get_bool = (f3_get_bool)need_sym(m->lib, "fmi3GetBoolean");
    m->set_bool = (f3_set_bool)need_sym(m->lib, "fmi3SetBoolean");
    m->set_i64 = (f3_set_i64)need_sym(m->lib, "fmi3SetInt64");
    m->set_str = (f3_set_str)need_sym(m->lib, "fmi3SetString");
}

static void instantiate3(fmu3 *m, const config *c, int side, bool event_mode) {
    const char *res = c->resource[side][0] ? c->resource[side] : NULL;
    m->inst = m->instantiate(side_name[side], c->token[side], res, false, false, event_mode, false,
                             NULL, 0, (void *)side_name[side], logger3, NULL);
    if (!m->inst) die("fmi3InstantiateCoSimulation(%s) failed", side_name[side]);
}

static void set_param3(fmu3 *m, const item *p) {
    switch (p->type) {
    case T_F64: {
        double v = parse_double(p->text, 0);
        check(m->set_f64(m->inst, p->vr, 1, &v, 1), "fmi3SetFloat64");
        break;
    }
    case T_BOOL: {
        bool v = strcmp(p->text, "0") != 0 && strcmp(p->text, "false") != 0;
        check(m->set_bool(m->inst, p->vr, 1, &v, 1), "fmi3SetBoolean");
        break;
    }
    case T_INT: {
        int64_t v = (int64_t)strtoll(p->text, NULL, 10);
        check(m->set_i64(m->inst, p->vr, 1, &v, 1), "fmi3SetInt64");
        break;
    }
    default: {
        const char *v = p->text;
        check(m->set_str(m->inst, p->vr, 1, &v, 1), "fmi3SetString");
    }
    }
}

/* the plant's outputs to the controller's inputs (FMI 3.0) */
static void couple3(fmu3 *ctl, fmu3 *plant, const config *c) {
    double f[MAX_VALUES];
    bool b[MAX_VALUES];
    for (size_t i = 0; i < c->ncouples; i++) {
        const item *it = &c->couples[i];
        if (it->type == T_F64) {
            check(plant->get_f64(plant->inst, it->vr, it->nvr, f, it->nvalues), "fmi3GetFloat64");
            check(ctl->set_f64(ctl->inst, it->vr2, it->nvr, f, it->nvalues), "fmi3SetFloat64");
        } else {
            check(plant->get_bool(plant->inst, it->vr, it->nvr, b, it->nvalues), "fmi3GetBoolean");
            check(ctl->set_bool(ctl->inst, it->vr2, it->nvr, b, it->nvalues), "fmi3SetBoolean");
        }
    }
}

static void record3(FILE *out, fmu3 *m[2], const config *c, long k, double t, const double *tau) {
    double f[MAX_VALUES];
    bool b[MAX_VALUES];
    put_long(out, k);
    put_hex(out, t);
    for (size_t i = 0; i < c->tau.nvalues; i++) put_hex(out, tau[i]);
    for (size_t i = 0; i < c->nrecords; i++) {
        const item *it = &c->records[i];
        fmu3 *x = m[it->side];
        if (it->type == T_F64) {
            check(x->get_f64(x->inst, it->vr, it->nvr, f, it->nvalues), "fmi3GetFloat64");
            for (size_t j = 0; j < it->nvalues; j++) put_hex(out, f[j]);
        } else {
            check(x->get_bool(x->inst, it->vr, it->nvr, b, it->nvalues), "fmi3GetBoolean");
            for (size_t j = 0; j < it->nvalues; j++) put_hex(out, b[j] ? 1.0 : 0.0);
        }
    }
    fputc('\n', out);
}

static void run3(const config *c, FILE *out) {
    fmu3 ctl, plant;
    fmu3 *both[2] = {&ctl, &plant};
    memset(&ctl, 0, sizeof ctl);
    memset(&plant, 0, sizeof plant);
    load3(&ctl, c->lib[CTL]);
    load3(&plant, c->lib[PLANT]);
    instantiate3(&ctl, c, CTL, true);
    instantiate3(&plant, c, PLANT, true); /* it has clocks too (its CAN terminal) */
    for (size_t i = 0; i < c->nparams; i++) set_param3(both[c->params[i].side], &c->params[i]);
    double t0 = 0.0, t_end = c->period * (double)c->steps;
    check(ctl.enter_init(ctl.inst, false, 0.0, t0, true, t_end), "fmi3EnterInitializationMode");
    if (c->has_sample_vr) {
        double ts;
        check(ctl.get_f64(ctl.inst, &c->sample_vr, 1, &ts, 1), "fmi3GetFloat64(sample_period)");
        if (ts != c->period) die("sample_period %a, config period %a", ts, c->period);
    }
    check(ctl.exit_init(ctl.inst), "fmi3ExitInitializationMode"); /* now in Event Mode */
    check(plant.enter_init(plant.inst, false, 0.0, t0, true, t_end), "fmi3EnterInitializationMode");
    check(plant.exit_init(plant.inst), "fmi3ExitInitializationMode");
    check(plant.enter_step(plant.inst), "fmi3EnterStepMode"); /* from Event Mode at t0 */

    bool on[8];
    for (size_t i = 0; i < c->nclocks; i++) on[i] = true;
    double tau[MAX_VALUES];
    for (long k = 0; k <= c->steps; k++) {
        double t = t0 + (double)k * c->period;
        /* controller tick */
        if (k > 0) check(ctl.enter_event(ctl.inst), "fmi3EnterEventMode");
        if (c->nclocks) check(ctl.set_clock(ctl.inst, c->clocks, c->nclocks, on), "fmi3SetClock");
        couple3(&ctl, &plant, c);
        check(ctl.get_f64(ctl.inst, c->tau.vr, c->tau.nvr, tau, c->tau.nvalues), "fmi3GetFloat64(tau)");
        for (int it = 0;; it++) {
            bool need = false, term = false, nom = false, val = false, next_def = false;
            double next = 0.0;
            check(ctl.update(ctl.inst, &need, &term, &nom, &val, &next_def, &next),
                  "fmi3UpdateDiscreteStates");
            if (term) die("controller asked to terminate at tick %ld", k);
            if (!need) break;
            if (it > 100) die("event iteration did not settle at tick %ld", k);
        }
        check(ctl.enter_step(ctl.inst), "fmi3EnterStepMode");
        record3(out, both, c, k, t, tau);
        if (k == c->steps) break; /* the last tick is recorded, not stepped over */
        double h = (t0 + (double)(k + 1) * c->period) - t;
        check(plant.set_f64(plant.inst, c->tau.vr2, c->tau.nvr, tau, c->tau.nvalues),
              "fmi3SetFloat64(tau)");
        for (int s = 0; s < 2; s++) {
            fmu3 *x = s == 0 ? &plant : &ctl;
            bool ev = false, term = false, early = false;
            double last = 0.0;
            check(x->do_step(x->inst, t, h, false, &ev, &term, &early, &last), "fmi3DoStep");
            if (term || early) die("%s: doStep at tick %ld: terminate %d early %d", side_name[s == 0],
                                   k, (int)term, (int)early);
        }
    }
    for (int s = 0; s < 2; s++) {
        check(both[s]->terminate(both[s]->inst), "fmi3Terminate");
        both[s]->free_instance(both[s]->inst);
        if (lib_close(both[s]->lib) != 0) die("unloading %s failed", side_name[s]);
    }
}

/* ---- FMI 2.0 ----------------------------------------------------------------------- */
typedef struct {
    lib_handle lib;
    void *inst;
    f2_instantiate instantiate;
    f2_setup setup;
    f2_inst enter_init, exit_init, terminate;
    f2_free free_instance;
    f2_do_step do_step;
    f2_get_real get_real;
    f2_set_real set_real;
    f2_get_bool get_bool;
    f2_set_bool set_bool;
    f2_set_int set_int;
    f2_set_str set_str;
} fmu2;

static f2_callbacks callbacks2;

static void load2(fmu2 *m, const char *path) {
    m->lib = lib_open(path);
    if (!m->lib) die("cannot load %s: %s", path, lib_error());
    m->instantiate = (f2_instantiate)need_sym(m->lib, "fmi2Instantiate");
    m->setup = (f2_setup)need_sym(m->lib, "fmi2SetupExperiment");
    m->enter_init = (f2_inst)need_sym(m->lib, "fmi2EnterInitializationMode");
    m->exit_init = (f2_inst)need_sym(m->lib, "fmi2ExitInitializationMode");
    m->terminate = (f2_inst)need_sym(m->lib, "fmi2Terminate");
    m->free_instance = (f2_free)need_sym(m->lib, "fmi2FreeInstance");
    m->do_step = (f2_do_step)need_sym(m->lib, "fmi2DoStep");
    m->get_real = (f2_get_real)need_sym(m->lib, "fmi2GetReal");
    m->set_real = (f2_set_real)need_sym(m->lib, "fmi2SetReal");
    m->get_bool = (f2_get_bool)need_sym(m->lib, "fmi2GetBoolean");
    m->set_bool = (f2_set_bool)need_sym(m->lib, "fmi2SetBoolean");
    m->set_int = (f2_set_int)need_sym(m->lib, "fmi2SetInteger");
    m->set_str = (f2_set_str)need_sym(m->lib, "fmi2SetString");
}

static void instantiate2(fmu2 *m, const config *c, int side) {
    callbacks2.logger = logger2;
    callbacks2.allocate_memory = calloc;
    callbacks2.free_memory = free;
    const char *res = c->resource[side][0] ? c->resource[side] : NULL;
    m->inst = m->instantiate(side_name[side], 1 /* fmi2CoSimulation */, c->token[side], res,
                             &callbacks2, 0, 0);
    if (!m->inst) die("fmi2Instantiate(%s) failed", side_name[side]);
}

static void set_param2(fmu2 *m, const item *p) {
    switch (p->type) {
    case T_F64: {
        double v = parse_double(p->text, 0);
        check(m->set_real(m->inst, p->vr, 1, &v), "fmi2SetReal");
        break;
    }
    case T_BOOL: {
        int v = strcmp(p->text, "0") != 0 && strcmp(p->text, "false") != 0;
        check(m->set_bool(m->inst, p->vr, 1, &v), "fmi2SetBoolean");
        break;
    }
    case T_INT: {
        int v = (int)strtol(p->text, NULL, 10);
        check(m->set_int(m->inst, p->vr, 1, &v), "fmi2SetInteger");
        break;
    }
    default: {
        const char *v = p->text;
        check(m->set_str(m->inst, p->vr, 1, &v), "fmi2SetString");
    }
    }
}

static void couple2(fmu2 *ctl, fmu2 *plant, const config *c) {
    double f[MAX_VALUES];
    int b[MAX_VALUES];
    for (size_t i = 0; i < c->ncouples; i++) {
        const item *it = &c->couples[i];
        if (it->type == T_F64) {
            check(plant->get_real(plant->inst, it->vr, it->nvr, f), "fmi2GetReal");
            check(ctl->set_real(ctl->inst, it->vr2, it->nvr, f), "fmi2SetReal");
        } else {
            check(plant->get_bool(plant->inst, it->vr, it->nvr, b), "fmi2GetBoolean");
            check(ctl->set_bool(ctl->inst, it->vr2, it->nvr, b), "fmi2SetBoolean");
        }
    }
}

static void record2(FILE *out, fmu2 *m[2], const config *c, int side, const double *tau) {
    double f[MAX_VALUES];
    int b[MAX_VALUES];
    if (tau)
        for (size_t i = 0; i < c->tau.nvalues; i++) put_hex(out, tau[i]);
    for (size_t i = 0; i < c->nrecords; i++) {
        const item *it = &c->records[i];
        if (it->side != side) continue;
        fmu2 *x = m[it->side];
        if (it->type == T_F64) {
            check(x->get_real(x->inst, it->vr, it->nvr, f), "fmi2GetReal");
            for (size_t j = 0; j < it->nvr; j++) put_hex(out, f[j]);
        } else {
            check(x->get_bool(x->inst, it->vr, it->nvr, b), "fmi2GetBoolean");
            for (size_t j = 0; j < it->nvr; j++) put_hex(out, b[j] ? 1.0 : 0.0);
        }
    }
}

static void run2(const config *c, FILE *out) {
    fmu2 ctl, plant;
    fmu2 *both[2] = {&ctl, &plant};
    memset(&ctl, 0, sizeof ctl);
    memset(&plant, 0, sizeof plant);
    load2(&ctl, c->lib[CTL]);
    load2(&plant, c->lib[PLANT]);
    instantiate2(&ctl, c, CTL);
    instantiate2(&plant, c, PLANT);
    double t0 = 0.0, t_end = c->period * (double)c->steps;
    /* as tests/fmi2_pair.py: plant, then controller into Initialization Mode */
    for (int s = 1; s >= 0; s--) {
        fmu2 *x = both[s];
        for (size_t i = 0; i < c->nparams; i++)
            if (c->params[i].side == s) set_param2(x, &c->params[i]);
        check(x->setup(x->inst, 0, 0.0, t0, 0, t_end), "fmi2SetupExperiment");
        check(x->enter_init(x->inst), "fmi2EnterInitializationMode");
    }
    if (c->has_sample_vr) {
        double ts;
        check(ctl.get_real(ctl.inst, &c->sample_vr, 1, &ts), "fmi2GetReal(sample_period)");
        if (ts != c->period) die("sample_period %a, config period %a", ts, c->period);
    }
    couple2(&ctl, &plant, c);
    check(plant.exit_init(plant.inst), "fmi2ExitInitializationMode");
    check(ctl.exit_init(ctl.inst), "fmi2ExitInitializationMode");
    double tau[MAX_VALUES];
    for (long k = 0; k < c->steps; k++) {
        double t = t0 + (double)k * c->period;
        double h = (t0 + (double)(k + 1) * c->period) - t;
        put_long(out, k);
        put_hex(out, t);
        record2(out, both, c, PLANT, NULL);
        couple2(&ctl, &plant, c);
        check(ctl.do_step(ctl.inst, t, h, 1), "fmi2DoStep(controller)");
        check(ctl.get_real(ctl.inst, c->tau.vr, c->tau.nvr, tau), "fmi2GetReal(tau)");
        record2(out, both, c, CTL, tau);
        fputc('\n', out);
        check(plant.set_real(plant.inst, c->tau.vr2, c->tau.nvr, tau), "fmi2SetReal(tau)");
        check(plant.do_step(plant.inst, t, h, 1), "fmi2DoStep(plant)");
    }
    for (int s = 0; s < 2; s++) {
        check(both[s]->terminate(both[s]->inst), "fmi2Terminate");
        both[s]->free_instance(both[s]->inst);
        if (lib_close(both[s]->lib) != 0) die("unloading %s failed", side_name[s]);
    }
}

/* load, instantiate, free, unload each library `loads` times (the unload
 * path: dlclose / FreeLibrary with no instance alive), after 20 warm-up cycles */
static void load_cycle(const config *c);
static void load_cycles(const config *c) {
    if (c->loads <= 0) return;
    /* warm-up: what the C runtime and the loader keep after the first cycles */
    for (int i = 0; i < 20; i++) load_cycle(c);
    size_t before = memory_bytes(), heap_before = heap_bytes();
    unsigned long tls_before = tls_probe();
    for (long i = 0; i < c->loads; i++) load_cycle(c);
    size_t after = memory_bytes(), heap_after = heap_bytes();
    unsigned long tls_after = tls_probe();
    /* on stdout: "loads N memory_before memory_after tls_before tls_after
     * heap_before heap_after" (bytes; the lowest free TLS index) */
    printf("loads %ld %lu %lu %lu %lu %lu %lu\n", c->loads, (unsigned long)before,
           (unsigned long)after, tls_before, tls_after, (unsigned long)heap_before,
           (unsigned long)heap_after);
    fflush(stdout);
}

static void load_cycle(const config *c) {
    for (int s = 0; s < 2; s++) {
        if (c->fmi == 3) {
            fmu3 m;
            memset(&m, 0, sizeof m);
            load3(&m, c->lib[s]);
            instantiate3(&m, c, s, true); /* both FMUs have clocks */
            m.free_instance(m.inst);
            if (lib_close(m.lib) != 0) die("unloading %s failed", side_name[s]);
        } else {
            fmu2 m;
            memset(&m, 0, sizeof m);
            load2(&m, c->lib[s]);
            instantiate2(&m, c, s);
            m.free_instance(m.inst);
            if (lib_close(m.lib) != 0) die("unloading %s failed", side_name[s]);
        }
    }
}

int main(int argc, char **argv) {
    if (argc != 3) die("usage: pair_host CONFIG OUTPUT");
    static config c;
    read_config(argv[1], &c);
    load_cycles(&c);
    FILE *out = fopen(argv[2], "wb");
    if (!out) die("cannot write %s", argv[2]);
    if (c.fmi == 3)
        run3(&c, out);
    else
        run2(&c, out);
    if (fclose(out) != 0) die("writing %s failed", argv[2]);
    return 0;
}
