/* An EGL program for tests/test_apitrace.py, traced with `apitrace trace -a egl`.
 *
 *   apitrace_egl OUT.rgba
 *
 * Mesa's surfaceless platform (no window system), a 40x30 pbuffer of exactly 8 bits per colour
 * channel (EGL sorts RGB565 or RGB10 configurations first otherwise), depth and stencil asked for,
 * desktop OpenGL bound, a smooth triangle over a clear; it reads its own framebuffer into
 * OUT.rgba (glReadPixels, GL_RGBA, rows bottom-up). */
#include <EGL/egl.h>
#include <GL/gl.h>
#include <stdio.h>

#define PLATFORM_SURFACELESS_MESA 0x31DD    /* EGL_MESA_platform_surfaceless */

#define W 40
#define H 30

int main(int argc, char **argv)
{
    EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                  EGL_DEPTH_SIZE, 16, EGL_STENCIL_SIZE, 8, EGL_NONE};
    EGLint surface_attributes[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    EGLConfig configs[64], config = NULL;
    EGLint count, red, green, blue;
    unsigned char pixels[W * H * 4];

    if (argc < 2) {
        fprintf(stderr, "usage: %s OUT.rgba\n", argv[0]);
        return 2;
    }
    EGLDisplay display = eglGetPlatformDisplay(PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (!eglInitialize(display, NULL, NULL) || !eglChooseConfig(display, config_attributes, configs, 64, &count))
        count = 0;
    for (EGLint i = 0; i < count && !config; i++) {
        eglGetConfigAttrib(display, configs[i], EGL_RED_SIZE, &red);
        eglGetConfigAttrib(display, configs[i], EGL_GREEN_SIZE, &green);
        eglGetConfigAttrib(display, configs[i], EGL_BLUE_SIZE, &blue);
        if (red == 8 && green == 8 && blue == 8)
            config = configs[i];
    }
    if (!config || !eglBindAPI(EGL_OPENGL_API)) {
        fprintf(stderr, "no EGL configuration for desktop OpenGL\n");
        return 1;
    }
    EGLSurface surface = eglCreatePbufferSurface(display, config, surface_attributes);
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
    if (!eglMakeCurrent(display, surface, surface, context)) {
        fprintf(stderr, "cannot make the context current\n");
        return 1;
    }
    glClearColor(0.5f, 0.25f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(-0.9f, -0.9f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(0.9f, -0.7f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(0.0f, 0.9f);
    glEnd();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    FILE *f = fopen(argv[1], "wb");
    fwrite(pixels, 1, sizeof pixels, f);
    fclose(f);
    eglSwapBuffers(display, surface);
    eglTerminate(display);
    return 0;
}
