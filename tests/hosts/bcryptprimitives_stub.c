/*
 * Test-only stand-in for Windows' bcryptprimitives.dll, which wine 8.0 does not
 * ship. Rust's standard library (1.78+) imports ProcessPrng from it for its
 * random seeds (HashMap keys); every Windows 10+ has the real DLL. Built by
 * tests/test_windows.py next to pair_host.exe (the application directory comes
 * first in the DLL search order) and never packaged into an FMU.
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x40000000u ? 0x40000000u : (ULONG)len;
        if (BCryptGenRandom(NULL, data, n, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
