/* step_fmu: a minimal FMI 2.0 co-simulation importer in C, built for Linux (gcc) and for
 * Windows (mingw-w64, run under Wine) by tests/python/test_windows.py, so that the linux64
 * and win64 binaries of an FMU can be stepped the same way and their outputs compared.
 *
 *   step_fmu BINARY GUID RESOURCE_URI START STOP STEP VR [VR...]
 *
 * loads BINARY, instantiates it for co-simulation, runs the experiment START..STOP with the
 * fixed step STEP, and prints "time value..." of the Real variables VR at the start and after
 * every tenth of the steps, with 17 significant digits. Exit status 0 only when every call
 * returned fmi2OK or fmi2Warning. The FMI types are declared here from the standard's
 * function signatures (FMI 2.0.4 sections 2.1 and 4.2); nothing else is needed. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t lib, const char *name) { return (void *)GetProcAddress(lib, name); }
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t lib, const char *name) { return dlsym(lib, name); }
#endif

typedef void *component_t;
typedef int status_t; /* fmi2OK 0, fmi2Warning 1, fmi2Discard 2, fmi2Error 3, fmi2Fatal 4 */

typedef struct {
    void (*logger)(void *, const char *, status_t, const char *, const char *, ...);
    void *(*allocate_memory)(size_t, size_t);
    void (*free_memory)(void *);
    void (*step_finished)(void *, status_t);
    void *component_environment;
} callbacks_t;

typedef component_t (*instantiate_t)(const char *, int, const char *, const char *,
                                     const callbacks_t *, int, int);
typedef status_t (*setup_experiment_t)(component_t, int, double, double, int, double);
typedef status_t (*component_call_t)(component_t);
typedef status_t (*do_step_t)(component_t, double, double, int);
typedef status_t (*get_real_t)(component_t, const unsigned int *, size_t, double *);
typedef void (*free_instance_t)(component_t);

static void logger(void *env, const char *instance, status_t status, const char *category,
                   const char *format, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", instance ? instance : "", status, category ? category : "");
    va_start(args, format);
    vfprintf(stderr, format, args);
    va_end(args);
    fputc('\n', stderr);
}

static void *resolve(library_t lib, const char *name) {
    void *f = symbol(lib, name);
    if (!f) {
        fprintf(stderr, "step_fmu: the binary does not export %s\n", name);
        exit(2);
    }
    return f;
}

static void check(status_t status, const char *call) {
    if (status > 1) {
        fprintf(stderr, "step_fmu: %s returned status %d\n", call, status);
        exit(1);
    }
}

static void print_row(double time, const double *values, size_t n) {
    size_t i;
    printf("%.17g", time);
    for (i = 0; i < n; i++) printf(" %.17g", values[i]);
    printf("\n");
}

int main(int argc, char **argv) {
    library_t lib;
    callbacks_t callbacks = {logger, calloc, free, NULL, NULL};
    component_t c;
    double start, stop, step, *values;
    unsigned int *vrs;
    size_t n, i;
    long steps, k, every;

    if (argc < 8) {
        fprintf(stderr, "usage: step_fmu BINARY GUID RESOURCE_URI START STOP STEP VR [VR...]\n");
        return 2;
    }
    start = atof(argv[4]);
    stop = atof(argv[5]);
    step = atof(argv[6]);
    n = (size_t)(argc - 7);
    vrs = malloc(n * sizeof *vrs);
    values = malloc(n * sizeof *values);
    for (i = 0; i < n; i++) vrs[i] = (unsigned int)strtoul(argv[7 + i], NULL, 10);

    lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "step_fmu: cannot load %s\n", argv[1]);
        return 2;
    }
    {
        instantiate_t instantiate = (instantiate_t)resolve(lib, "fmi2Instantiate");
        setup_experiment_t setup = (setup_experiment_t)resolve(lib, "fmi2SetupExperiment");
        component_call_t enter = (component_call_t)resolve(lib, "fmi2EnterInitializationMode");
        component_call_t exit_init = (component_call_t)resolve(lib, "fmi2ExitInitializationMode");
        component_call_t terminate = (component_call_t)resolve(lib, "fmi2Terminate");
        do_step_t do_step = (do_step_t)resolve(lib, "fmi2DoStep");
        get_real_t get_real = (get_real_t)resolve(lib, "fmi2GetReal");
        free_instance_t free_instance = (free_instance_t)resolve(lib, "fmi2FreeInstance");

        c = instantiate("step_fmu", 1, argv[2], argv[3], &callbacks, 0, 0);
        if (!c) {
            fprintf(stderr, "step_fmu: fmi2Instantiate returned NULL\n");
            return 1;
        }
        check(setup(c, 0, 0.0, start, 1, stop), "fmi2SetupExperiment");
        check(enter(c), "fmi2EnterInitializationMode");
        check(exit_init(c), "fmi2ExitInitializationMode");
        check(get_real(c, vrs, n, values), "fmi2GetReal");
        print_row(start, values, n);
        steps = (long)((stop - start) / step + 0.5);
        every = steps / 10 > 0 ? steps / 10 : 1;
        for (k = 0; k < steps; k++) {
            /* the same communication points as a master that counts steps */
            double t = start + (double)k * step;
            check(do_step(c, t, step, 1), "fmi2DoStep");
            if ((k + 1) % every == 0 || k + 1 == steps) {
                check(get_real(c, vrs, n, values), "fmi2GetReal");
                print_row(start + (double)(k + 1) * step, values, n);
            }
        }
        check(terminate(c), "fmi2Terminate");
        free_instance(c);
    }
    free(vrs);
    free(values);
    return 0;
}
