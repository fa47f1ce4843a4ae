// Answers for the calls raptor and librdf make into three libraries that Debian 12 ships no usable
// static archive of (cmake/FindRedland.cmake): libcurl (raptor's URI fetching: its static archive
// needs Kerberos, LDAP, RTMP, SSH and p11-kit, which have none), libxslt (raptor's GRDDL parser: no
// archive) and libltdl (librdf's storage plugins: a plugin is a shared library, which a static
// program must not load). The home graph reads Turtle from memory, keeps its triples in memory and
// runs SPARQL over them, so none of this is needed: every call fails or does nothing, so that a
// query naming a remote SERVICE or a URI to fetch gets an error instead of network traffic.
// Signatures follow the libraries' documented C interfaces; handles are opaque pointers here.
#include <cstddef>

extern "C" {

// libcurl: 0 is CURLE_OK, 2 is CURLE_FAILED_INIT.
int curl_global_init(long) { return 0; }
void curl_global_cleanup() {}
void* curl_easy_init() { return nullptr; }
int curl_easy_setopt(void*, int, ...) { return 2; }
int curl_easy_getinfo(void*, int, ...) { return 2; }
int curl_easy_perform(void*) { return 2; }
void curl_easy_cleanup(void*) {}
long curl_getdate(const char*, const long*) { return -1; }
void* curl_slist_append(void*, const char*) { return nullptr; }
void curl_slist_free_all(void*) {}

// libltdl: no search path, no file found, nothing opened.
int lt_dlinit() { return 0; }
int lt_dlexit() { return 0; }
const char* lt_dlgetsearchpath() { return nullptr; }
int lt_dlsetsearchpath(const char*) { return 0; }
int lt_dlforeachfile(const char*, int (*)(const char*, void*), void*) { return 0; }
void* lt_dlopenext(const char*) { return nullptr; }
const void* lt_dlgetinfo(void*) { return nullptr; }
void* lt_dlsym(void*, const char*) { return nullptr; }
int lt_dlclose(void*) { return 0; }

// libxslt: no security preferences object, no style sheet, no transformation.
void* xsltGenericErrorContext = nullptr;
void* xsltGenericError = nullptr;
void* xsltNewSecurityPrefs() { return nullptr; }
void xsltFreeSecurityPrefs(void*) {}
int xsltSetSecurityPrefs(void*, int, void*) { return -1; }
int xsltSecurityForbid(void*, void*, const char*) { return 0; }
void* xsltGetDefaultSecurityPrefs() { return nullptr; }
void xsltSetDefaultSecurityPrefs(void*) {}
int xsltSetCtxtSecurityPrefs(void*, void*) { return -1; }
void xsltCleanupGlobals() {}
void xsltSetGenericErrorFunc(void*, void*) {}
void xsltSetTransformErrorFunc(void*, void*, void*) {}
void* xsltParseStylesheetDoc(void*) { return nullptr; }
void* xsltNewTransformContext(void*, void*) { return nullptr; }
void xsltFreeTransformContext(void*) {}
void xsltFreeStylesheet(void*) {}
void* xsltApplyStylesheetUser(void*, void*, const char**, const char*, void*, void*) { return nullptr; }
int xsltSaveResultToString(void*, int*, void*, void*) { return -1; }

}  // extern "C"
