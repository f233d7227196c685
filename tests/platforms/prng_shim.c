/*
 * Test scaffolding only, never shipped in the .fmu: Rust's std (1.78 and later) imports
 * ProcessPrng from bcryptprimitives.dll, which Wine 8 does not provide. This stand-in, built
 * as bcryptprimitives.dll beside the Windows test host, forwards to RtlGenRandom
 * (advapi32's SystemFunction036), which Wine has.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
