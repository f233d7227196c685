/*
 * A minimal FMI 2.0 Co-Simulation host in C, compiled twice by tests/platforms/test_windows.py:
 * natively for Linux (loading binaries/linux64/<id>.so) and with mingw-w64 for Windows (loading
 * binaries/win64/<id>.dll, run under Wine). Both runs must give the same numbers.
 *
 * Usage: fmuhost LIBRARY GUID RESOURCE_URI INSTANCE STOP DT OUT_CSV [ARG...]
 *   heave=VR_DOWN,VR_V_DOWN,VR_A_DOWN  the paper's heave z = sin(0.5 pi t), its rate and
 *                                      acceleration, set exactly before every step
 *   string=VR:VALUE                    an fmi2SetString before initialization (log.path)
 *   boolean=VR:0|1                     an fmi2SetBoolean before initialization
 *   integer=VR:N                       an fmi2SetInteger before initialization
 *   logging=1                          instantiate with loggingOn (every category to stderr)
 *   outputs=VR,VR,...                  the Reals written to OUT_CSV after every step
 * The lifecycle: fmi2GetVersion, fmi2GetTypesPlatform, fmi2Instantiate, fmi2SetupExperiment,
 * fmi2EnterInitializationMode, fmi2ExitInitializationMode, (fmi2SetReal, fmi2DoStep,
 * fmi2GetReal) per step, fmi2Terminate, fmi2FreeInstance. Any status other than fmi2OK, or a
 * logger message of status fmi2Error or worse, exits non-zero.
 * The FMI 2.0 types below are declared here from the standard's text (section 2.1).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(lib_t l, const char *n) { return (void *)GetProcAddress(l, n); }
static void lib_close(lib_t l) { FreeLibrary(l); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *n) { return dlsym(l, n); }
static void lib_close(lib_t l) { dlclose(l); }
#endif

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef const char *(*GetStr)(void);
typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                      fmi2Real);
typedef fmi2Status (*OnC)(fmi2Component);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*RealIO)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetString)(fmi2Component, const fmi2ValueReference *, size_t,
                                const fmi2String *);
typedef fmi2Status (*SetBoolean)(fmi2Component, const fmi2ValueReference *, size_t,
                                 const fmi2Boolean *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t,
                                 const int *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

#define MAX_VR 512
#define MAX_STR 8

static int logged_errors = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list ap;
    (void)env;
    fprintf(stderr, "[%s] %s (status %d): ", name ? name : "?", category ? category : "?",
            (int)status);
    va_start(ap, message);
    vfprintf(stderr, message ? message : "", ap);
    va_end(ap);
    fputc('\n', stderr);
    if (status >= fmi2Error) logged_errors++;
}

static void die(const char *what) {
    fprintf(stderr, "fmuhost: %s\n", what);
    exit(1);
}

static void *need(lib_t lib, const char *name) {
    void *f = lib_sym(lib, name);
    if (!f) {
        fprintf(stderr, "fmuhost: the library does not export %s\n", name);
        exit(1);
    }
    return f;
}

static void check(fmi2Status s, const char *call) {
    if (s != fmi2OK) {
        fprintf(stderr, "fmuhost: %s returned status %d\n", call, (int)s);
        exit(1);
    }
}

/* "1,2,3" into vrs; returns the count. */
static size_t parse_vrs(const char *list, fmi2ValueReference *vrs) {
    size_t n = 0;
    const char *p = list;
    while (*p && n < MAX_VR) {
        char *end;
        unsigned long v = strtoul(p, &end, 10);
        if (end == p) die("bad value reference list");
        vrs[n++] = (fmi2ValueReference)v;
        p = (*end == ',') ? end + 1 : end;
    }
    return n;
}

int main(int argc, char **argv) {
    static fmi2ValueReference out_vr[MAX_VR], heave_vr[3], str_vr[MAX_STR], bool_vr[MAX_STR];
    static fmi2Real out[MAX_VR];
    fmi2String str_val[MAX_STR];
    fmi2Boolean bool_val[MAX_STR];
    fmi2ValueReference int_vr[MAX_STR];
    int int_val[MAX_STR];
    size_t n_out = 0, n_heave = 0, n_str = 0, n_bool = 0, n_int = 0;
    int logging_on = 0;
    int i;
    if (argc < 8) die("usage: fmuhost LIBRARY GUID RESOURCE_URI INSTANCE STOP DT OUT_CSV [ARG...]");
    const char *path = argv[1], *guid = argv[2], *resources = argv[3], *instance = argv[4];
    double stop = atof(argv[5]), dt = atof(argv[6]);
    for (i = 8; i < argc; i++) {
        if (strncmp(argv[i], "heave=", 6) == 0) {
            n_heave = parse_vrs(argv[i] + 6, heave_vr);
            if (n_heave != 3) die("heave= needs three value references");
        } else if (strncmp(argv[i], "outputs=", 8) == 0) {
            n_out = parse_vrs(argv[i] + 8, out_vr);
        } else if (strncmp(argv[i], "string=", 7) == 0 && n_str < MAX_STR) {
            char *colon = strchr(argv[i] + 7, ':');
            if (!colon) die("string= needs VR:VALUE");
            *colon = '\0';
            str_vr[n_str] = (fmi2ValueReference)strtoul(argv[i] + 7, NULL, 10);
            str_val[n_str++] = colon + 1;
        } else if (strcmp(argv[i], "logging=1") == 0) {
            logging_on = 1;
        } else if (strncmp(argv[i], "integer=", 8) == 0 && n_int < MAX_STR) {
            char *colon = strchr(argv[i] + 8, ':');
            if (!colon) die("integer= needs VR:N");
            int_vr[n_int] = (fmi2ValueReference)strtoul(argv[i] + 8, NULL, 10);
            int_val[n_int++] = atoi(colon + 1);
        } else if (strncmp(argv[i], "boolean=", 8) == 0 && n_bool < MAX_STR) {
            char *colon = strchr(argv[i] + 8, ':');
            if (!colon) die("boolean= needs VR:0 or VR:1");
            bool_vr[n_bool] = (fmi2ValueReference)strtoul(argv[i] + 8, NULL, 10);
            bool_val[n_bool++] = atoi(colon + 1) != 0;
        } else {
            fprintf(stderr, "fmuhost: unknown argument %s\n", argv[i]);
            return 1;
        }
    }
    if (!(stop > 0) || !(dt > 0)) die("STOP and DT must be positive");

    lib_t lib = lib_open(path);
    if (!lib) {
        fprintf(stderr, "fmuhost: cannot load %s\n", path);
        return 1;
    }
    const char *version = ((GetStr)need(lib, "fmi2GetVersion"))();
    const char *types = ((GetStr)need(lib, "fmi2GetTypesPlatform"))();
    if (strcmp(version, "2.0") != 0 || strcmp(types, "default") != 0) {
        fprintf(stderr, "fmuhost: version %s, types platform %s\n", version, types);
        return 1;
    }
    Instantiate instantiate = (Instantiate)need(lib, "fmi2Instantiate");
    SetupExperiment setup = (SetupExperiment)need(lib, "fmi2SetupExperiment");
    OnC enter_init = (OnC)need(lib, "fmi2EnterInitializationMode");
    OnC exit_init = (OnC)need(lib, "fmi2ExitInitializationMode");
    OnC terminate = (OnC)need(lib, "fmi2Terminate");
    FreeInstance free_instance = (FreeInstance)need(lib, "fmi2FreeInstance");
    RealIO set_real = (RealIO)need(lib, "fmi2SetReal");
    RealIO get_real = (RealIO)need(lib, "fmi2GetReal");
    SetString set_string = (SetString)need(lib, "fmi2SetString");
    SetBoolean set_boolean = (SetBoolean)need(lib, "fmi2SetBoolean");
    SetInteger set_integer = (SetInteger)need(lib, "fmi2SetInteger");
    DoStep do_step = (DoStep)need(lib, "fmi2DoStep");

    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate(instance, fmi2CoSimulation, guid, resources, &cb, 0, logging_on);
    if (!c) die("fmi2Instantiate returned NULL");
    check(setup(c, 0, 0.0, 0.0, 1, stop), "fmi2SetupExperiment");
    if (n_str) check(set_string(c, str_vr, n_str, str_val), "fmi2SetString");
    if (n_bool) check(set_boolean(c, bool_vr, n_bool, bool_val), "fmi2SetBoolean");
    if (n_int) check(set_integer(c, int_vr, n_int, int_val), "fmi2SetInteger");
    check(enter_init(c), "fmi2EnterInitializationMode");

    const double w = 0.5 * 3.14159265358979323846;
    long steps = (long)floor(stop / dt + 0.5), k;
    double heave[3];
    FILE *csv = fopen(argv[7], "wb");
    if (!csv) die("cannot open OUT_CSV");
    for (k = 0; k <= steps; k++) {
        double t = (double)k * dt;
        if (n_heave) {
            heave[0] = sin(w * t);
            heave[1] = w * cos(w * t);
            heave[2] = -w * w * sin(w * t);
            check(set_real(c, heave_vr, 3, heave), "fmi2SetReal");
        }
        if (k == 0) check(exit_init(c), "fmi2ExitInitializationMode");
        if (n_out) check(get_real(c, out_vr, n_out, out), "fmi2GetReal");
        fprintf(csv, "%.17g", t);
        for (i = 0; i < (int)n_out; i++) fprintf(csv, ",%.17g", out[i]);
        fputc('\n', csv);
        if (k < steps) check(do_step(c, t, dt, 1), "fmi2DoStep");
    }
    fclose(csv);
    check(terminate(c), "fmi2Terminate");
    free_instance(c);
    lib_close(lib);
    if (logged_errors) die("the FMU logged errors");
    printf("fmuhost: %ld steps of %g s, %d outputs\n", steps, dt, (int)n_out);
    return 0;
}
