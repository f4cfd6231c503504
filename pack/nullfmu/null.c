/* NullFMU: an FMI 2.0 Co-Simulation FMU that computes nothing.
 *
 * pack/bench builds it with the C compiler and times fmpy's simulate_fmu on it
 * exactly as on USMContact.fmu (row cs_fmpy_archive_null): what fmpy's call
 * costs with no model behind it, so the archive row can be read against the
 * importer's own floor. Every function fmpy loads exists and returns fmi2OK
 * (the state functions fmi2Error: the FMU declares it cannot save states);
 * fmi2GetReal returns 0 for every variable. Not shipped, not a model. */
#include <stddef.h>
#include <stdlib.h>

typedef void *Component;
typedef void *State;
typedef unsigned int Ref;
typedef int Status; /* fmi2OK = 0, fmi2Error = 3 */
enum { OK = 0, ERROR = 3 };

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }
Status fmi2SetDebugLogging(Component c, int on, size_t n, const char *const cat[]) {
    (void)c; (void)on; (void)n; (void)cat; return OK;
}
Component fmi2Instantiate(const char *name, int type, const char *guid, const char *location,
                          const void *functions, int visible, int logging) {
    (void)name; (void)type; (void)guid; (void)location; (void)functions; (void)visible; (void)logging;
    return calloc(1, sizeof(double));
}
void fmi2FreeInstance(Component c) { free(c); }
Status fmi2SetupExperiment(Component c, int tol_defined, double tol, double t0, int stop_defined,
                           double stop) {
    (void)c; (void)tol_defined; (void)tol; (void)t0; (void)stop_defined; (void)stop; return OK;
}
Status fmi2EnterInitializationMode(Component c) { (void)c; return OK; }
Status fmi2ExitInitializationMode(Component c) { (void)c; return OK; }
Status fmi2Terminate(Component c) { (void)c; return OK; }
Status fmi2Reset(Component c) { (void)c; return OK; }

Status fmi2GetReal(Component c, const Ref vr[], size_t n, double v[]) {
    (void)c; (void)vr; for (size_t i = 0; i < n; i++) v[i] = 0.0; return OK;
}
Status fmi2GetInteger(Component c, const Ref vr[], size_t n, int v[]) {
    (void)c; (void)vr; for (size_t i = 0; i < n; i++) v[i] = 0; return OK;
}
Status fmi2GetBoolean(Component c, const Ref vr[], size_t n, int v[]) {
    (void)c; (void)vr; for (size_t i = 0; i < n; i++) v[i] = 0; return OK;
}
Status fmi2GetString(Component c, const Ref vr[], size_t n, const char *v[]) {
    (void)c; (void)vr; for (size_t i = 0; i < n; i++) v[i] = ""; return OK;
}
Status fmi2SetReal(Component c, const Ref vr[], size_t n, const double v[]) {
    (void)c; (void)vr; (void)n; (void)v; return OK;
}
Status fmi2SetInteger(Component c, const Ref vr[], size_t n, const int v[]) {
    (void)c; (void)vr; (void)n; (void)v; return OK;
}
Status fmi2SetBoolean(Component c, const Ref vr[], size_t n, const int v[]) {
    (void)c; (void)vr; (void)n; (void)v; return OK;
}
Status fmi2SetString(Component c, const Ref vr[], size_t n, const char *const v[]) {
    (void)c; (void)vr; (void)n; (void)v; return OK;
}

Status fmi2GetFMUstate(Component c, State *s) { (void)c; (void)s; return ERROR; }
Status fmi2SetFMUstate(Component c, State s) { (void)c; (void)s; return ERROR; }
Status fmi2FreeFMUstate(Component c, State *s) { (void)c; (void)s; return ERROR; }
Status fmi2SerializedFMUstateSize(Component c, State s, size_t *size) {
    (void)c; (void)s; (void)size; return ERROR;
}
Status fmi2SerializeFMUstate(Component c, State s, char bytes[], size_t size) {
    (void)c; (void)s; (void)bytes; (void)size; return ERROR;
}
Status fmi2DeSerializeFMUstate(Component c, const char bytes[], size_t size, State *s) {
    (void)c; (void)bytes; (void)size; (void)s; return ERROR;
}
Status fmi2GetDirectionalDerivative(Component c, const Ref u[], size_t nu, const Ref z[], size_t nz,
                                    const double dv[], double dz[]) {
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz; return ERROR;
}

Status fmi2SetRealInputDerivatives(Component c, const Ref vr[], size_t n, const int order[],
                                   const double v[]) {
    (void)c; (void)vr; (void)n; (void)order; (void)v; return ERROR;
}
Status fmi2GetRealOutputDerivatives(Component c, const Ref vr[], size_t n, const int order[],
                                    double v[]) {
    (void)c; (void)vr; (void)n; (void)order; (void)v; return ERROR;
}
Status fmi2DoStep(Component c, double t, double h, int no_prior) {
    (void)c; (void)t; (void)h; (void)no_prior; return OK;
}
Status fmi2CancelStep(Component c) { (void)c; return OK; }
Status fmi2GetStatus(Component c, int kind, int *v) { (void)c; (void)kind; (void)v; return ERROR; }
Status fmi2GetRealStatus(Component c, int kind, double *v) { (void)c; (void)kind; (void)v; return ERROR; }
Status fmi2GetIntegerStatus(Component c, int kind, int *v) { (void)c; (void)kind; (void)v; return ERROR; }
Status fmi2GetBooleanStatus(Component c, int kind, int *v) { (void)c; (void)kind; (void)v; return ERROR; }
Status fmi2GetStringStatus(Component c, int kind, const char **v) {
    (void)c; (void)kind; (void)v; return ERROR;
}
