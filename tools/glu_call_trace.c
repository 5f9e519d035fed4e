/* glu_call_trace.c: an LD_PRELOAD library that writes down the GL calls libGLU makes (the
 * evaluator, primitive, attribute and query calls its NURBS renderer uses), one line per call,
 * into the file named by $GLU_TRACE, then makes the call. libGLU binds its GL calls through the
 * dynamic linker, so the preloaded definitions see them; PyOpenGL's own calls (by dlsym on its
 * library handle) pass by. tests/test_glu_nurbs.py compares softrender's GLU NURBS calls with
 * these, call by call.
 *
 *   cc -shared -fPIC -O1 -o glu_call_trace.so tools/glu_call_trace.c -ldl
 *   GLU_TRACE=calls.txt LD_PRELOAD=$PWD/glu_call_trace.so python program.py
 *
 * glu_trace_mark(name), called by the program itself (ctypes), writes "# name": one trace can
 * hold several cases.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
typedef unsigned int GLenum; typedef float GLfloat; typedef int GLint; typedef unsigned int GLbitfield; typedef double GLdouble; typedef unsigned char GLboolean;
static FILE *out(void){ static FILE *f; if(!f){ const char *p=getenv("GLU_TRACE"); f=p?fopen(p,"w"):stderr; setvbuf(f,NULL,_IOLBF,0);} return f; }
#define REAL(name, type) static void *real_p; if(!real_p) real_p=dlsym(RTLD_NEXT, name); __typeof__(type) real=(__typeof__(type))real_p; (void)0;
void glBegin(GLenum m){ REAL("glBegin", void(*)(GLenum)); fprintf(out(),"glBegin %u\n",m); real(m);}
void glEnd(void){ REAL("glEnd", void(*)(void)); fprintf(out(),"glEnd\n"); real();}
void glVertex3fv(const GLfloat*v){ REAL("glVertex3fv", void(*)(const GLfloat*)); fprintf(out(),"glVertex3fv %.9g %.9g %.9g\n",v[0],v[1],v[2]); real(v);}
void glNormal3fv(const GLfloat*v){ REAL("glNormal3fv", void(*)(const GLfloat*)); fprintf(out(),"glNormal3fv %.9g %.9g %.9g\n",v[0],v[1],v[2]); real(v);}
void glVertex2fv(const GLfloat*v){ REAL("glVertex2fv", void(*)(const GLfloat*)); fprintf(out(),"glVertex2fv %.9g %.9g\n",v[0],v[1]); real(v);}
void glVertex2f(GLfloat a,GLfloat b){ REAL("glVertex2f", void(*)(GLfloat,GLfloat)); fprintf(out(),"glVertex2f %.9g %.9g\n",a,b); real(a,b);}
void glVertex3f(GLfloat a,GLfloat b,GLfloat c){ REAL("glVertex3f", void(*)(GLfloat,GLfloat,GLfloat)); fprintf(out(),"glVertex3f %.9g %.9g %.9g\n",a,b,c); real(a,b,c);}
void glNormal3f(GLfloat a,GLfloat b,GLfloat c){ REAL("glNormal3f", void(*)(GLfloat,GLfloat,GLfloat)); fprintf(out(),"glNormal3f %.9g %.9g %.9g\n",a,b,c); real(a,b,c);}
void glColor3f(GLfloat a,GLfloat b,GLfloat c){ REAL("glColor3f", void(*)(GLfloat,GLfloat,GLfloat)); fprintf(out(),"glColor3f %.9g %.9g %.9g\n",a,b,c); real(a,b,c);}
void glEnable(GLenum c){ REAL("glEnable", void(*)(GLenum)); fprintf(out(),"glEnable %u\n",c); real(c);}
void glDisable(GLenum c){ REAL("glDisable", void(*)(GLenum)); fprintf(out(),"glDisable %u\n",c); real(c);}
GLboolean glIsEnabled(GLenum c){ REAL("glIsEnabled", GLboolean(*)(GLenum)); GLboolean r=real(c); fprintf(out(),"glIsEnabled %u -> %u\n",c,r); return r;}
void glEvalCoord2f(GLfloat a,GLfloat b){ REAL("glEvalCoord2f", void(*)(GLfloat,GLfloat)); fprintf(out(),"glEvalCoord2f %.9g %.9g\n",a,b); real(a,b);}
void glEvalCoord1f(GLfloat a){ REAL("glEvalCoord1f", void(*)(GLfloat)); fprintf(out(),"glEvalCoord1f %.9g\n",a); real(a);}
void glEvalPoint2(GLint a,GLint b){ REAL("glEvalPoint2", void(*)(GLint,GLint)); fprintf(out(),"glEvalPoint2 %d %d\n",a,b); real(a,b);}
void glEvalPoint1(GLint a){ REAL("glEvalPoint1", void(*)(GLint)); fprintf(out(),"glEvalPoint1 %d\n",a); real(a);}
void glEvalMesh2(GLenum m,GLint a,GLint b,GLint c,GLint d){ REAL("glEvalMesh2", void(*)(GLenum,GLint,GLint,GLint,GLint)); fprintf(out(),"glEvalMesh2 %u %d %d %d %d\n",m,a,b,c,d); real(m,a,b,c,d);}
void glEvalMesh1(GLenum m,GLint a,GLint b){ REAL("glEvalMesh1", void(*)(GLenum,GLint,GLint)); fprintf(out(),"glEvalMesh1 %u %d %d\n",m,a,b); real(m,a,b);}
void glPolygonMode(GLenum f,GLenum m){ REAL("glPolygonMode", void(*)(GLenum,GLenum)); fprintf(out(),"glPolygonMode %u %u\n",f,m); real(f,m);}
void glPushAttrib(GLbitfield m){ REAL("glPushAttrib", void(*)(GLbitfield)); fprintf(out(),"glPushAttrib 0x%x\n",m); real(m);}
void glPopAttrib(void){ REAL("glPopAttrib", void(*)(void)); fprintf(out(),"glPopAttrib\n"); real();}
void glMapGrid2f(GLint un,GLfloat u1,GLfloat u2,GLint vn,GLfloat v1,GLfloat v2){ REAL("glMapGrid2f", void(*)(GLint,GLfloat,GLfloat,GLint,GLfloat,GLfloat)); fprintf(out(),"glMapGrid2f %d %.9g %.9g %d %.9g %.9g\n",un,u1,u2,vn,v1,v2); real(un,u1,u2,vn,v1,v2);}
void glMapGrid2d(GLint un,GLdouble u1,GLdouble u2,GLint vn,GLdouble v1,GLdouble v2){ REAL("glMapGrid2d", void(*)(GLint,GLdouble,GLdouble,GLint,GLdouble,GLdouble)); fprintf(out(),"glMapGrid2d %d %.17g %.17g %d %.17g %.17g\n",un,u1,u2,vn,v1,v2); real(un,u1,u2,vn,v1,v2);}
void glMapGrid1f(GLint un,GLfloat u1,GLfloat u2){ REAL("glMapGrid1f", void(*)(GLint,GLfloat,GLfloat)); fprintf(out(),"glMapGrid1f %d %.9g %.9g\n",un,u1,u2); real(un,u1,u2);}
void glMap2f(GLenum t,GLfloat u1,GLfloat u2,GLint us,GLint uo,GLfloat v1,GLfloat v2,GLint vs,GLint vo,const GLfloat*p){ REAL("glMap2f", void(*)(GLenum,GLfloat,GLfloat,GLint,GLint,GLfloat,GLfloat,GLint,GLint,const GLfloat*)); fprintf(out(),"glMap2f %u %.9g %.9g %d %d %.9g %.9g %d %d",t,u1,u2,us,uo,v1,v2,vs,vo);
 int k = (t==0xDB8||t==0xDB4)?4:(t==0xDB7||t==0xDB2)?3:(t==0xDB6)?4:(t==0xDB5)?3:(t==0xDB3)?2:(t==0xDB1)?1:(t==0xDB0)?4:4; /* by target */
 for(int i=0;i<uo;i++) for(int j=0;j<vo;j++) for(int c=0;c<k;c++) fprintf(out()," %.9g",p[i*us+j*vs+c]); fprintf(out(),"\n"); real(t,u1,u2,us,uo,v1,v2,vs,vo,p);}
void glMap1f(GLenum t,GLfloat u1,GLfloat u2,GLint s,GLint o,const GLfloat*p){ REAL("glMap1f", void(*)(GLenum,GLfloat,GLfloat,GLint,GLint,const GLfloat*)); fprintf(out(),"glMap1f %u %.9g %.9g %d %d",t,u1,u2,s,o);
 int k = (t==0xD98||t==0xD94)?4:(t==0xD97||t==0xD92)?3:(t==0xD96)?4:(t==0xD95)?3:(t==0xD93)?2:(t==0xD91)?1:(t==0xD90)?4:4;
 for(int i=0;i<o;i++) for(int c=0;c<k;c++) fprintf(out()," %.9g",p[i*s+c]); fprintf(out(),"\n"); real(t,u1,u2,s,o,p);}
void glGetIntegerv(GLenum p,GLint*v){ REAL("glGetIntegerv", void(*)(GLenum,GLint*)); real(p,v); fprintf(out(),"glGetIntegerv %u\n",p);}
void glGetFloatv(GLenum p,GLfloat*v){ REAL("glGetFloatv", void(*)(GLenum,GLfloat*)); real(p,v); fprintf(out(),"glGetFloatv %u\n",p);}
void glu_trace_mark(const char *name){ fprintf(out(),"# %s\n",name); }
