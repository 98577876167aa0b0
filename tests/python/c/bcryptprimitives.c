/* A stand-in for bcryptprimitives.dll, for Wine 8.0 (Debian 12) only: Windows has carried the
 * DLL since Windows 8, and the Rust standard library imports its ProcessPrng (the random
 * keys of HashMap), but this Wine does not provide it. tests/python/test_windows.py builds
 * this file with mingw-w64 and puts it beside the test importer when Wine lacks the DLL.
 * ProcessPrng(data, length) fills the buffer with random bytes and returns TRUE; here they
 * come from RtlGenRandom (advapi32's SystemFunction036), which Wine has. */
#include <windows.h>
#include <ntsecapi.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!RtlGenRandom(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
