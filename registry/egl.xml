<?xml version="1.0" encoding="UTF-8"?>
<registry>
    <comment>
Supplement registry for EGL, in the same XML schema as the Khronos gl.xml and
glx.xml. No EGL registry XML is available on the build systems this project
targets, so this file is maintained with the project. It was written from the
published EGL 1.5 specification and the specifications of the extensions
listed below, and checked against the system EGL/egl.h, EGL/eglext.h and
EGL/eglplatform.h headers.

Scope: EGL 1.0 through 1.5 core, plus the display, device and context
extensions the loader uses. Each feature element requires exactly what that
EGL version added, following the version blocks of egl.h.
    </comment>

    <!-- SECTION: types. The native window-system types and the khronos_*
         integer types are declared by EGL/eglplatform.h (which itself pulls in
         KHR/khrplatform.h); the placeholders below only record that. -->
    <types>
        <type name="eglplatform">#include &lt;EGL/eglplatform.h&gt;</type>
        <type name="khronos_int32_t" requires="eglplatform"/>
        <type name="khronos_utime_nanoseconds_t" requires="eglplatform"/>
        <type name="EGLNativeDisplayType" requires="eglplatform"/>
        <type name="EGLNativeWindowType" requires="eglplatform"/>
        <type name="EGLNativePixmapType" requires="eglplatform"/>

            <!-- Scalar types -->
        <type name="EGLint" requires="eglplatform"/>
        <type>typedef unsigned int <name>EGLBoolean</name>;</type>
        <type>typedef unsigned int <name>EGLenum</name>;</type>
        <type requires="eglplatform">typedef intptr_t <name>EGLAttrib</name>;</type>
        <type requires="khronos_utime_nanoseconds_t">typedef khronos_utime_nanoseconds_t <name>EGLTime</name>;</type>

            <!-- Opaque handles -->
        <type>typedef void *<name>EGLDisplay</name>;</type>
        <type>typedef void *<name>EGLConfig</name>;</type>
        <type>typedef void *<name>EGLSurface</name>;</type>
        <type>typedef void *<name>EGLContext</name>;</type>
        <type>typedef void *<name>EGLClientBuffer</name>;</type>
        <type>typedef void *<name>EGLSync</name>;</type>
        <type>typedef void *<name>EGLImage</name>;</type>

            <!-- Generic function pointer returned by eglGetProcAddress -->
        <type>typedef void (*<name>__eglMustCastToProperFunctionPointerType</name>)(void);</type>

            <!-- Extension types -->
        <type>typedef void *<name>EGLDeviceEXT</name>;</type>
        <type requires="eglplatform">typedef intptr_t <name>EGLAttribKHR</name>;</type>
        <type>typedef void *<name>EGLSyncKHR</name>;</type>
        <type>typedef void *<name>EGLImageKHR</name>;</type>
        <type requires="khronos_utime_nanoseconds_t">typedef khronos_utime_nanoseconds_t <name>EGLTimeKHR</name>;</type>
    </types>

    <!-- SECTION: enumerants. Blocks are arranged by what the tokens are used
         for; a token that is valid in several places lists every group. -->

    <enums namespace="EGL" group="Boolean" comment="EGLBoolean values">
        <enum value="0"             name="EGL_FALSE"                                group="Boolean"/>
        <enum value="1"             name="EGL_TRUE"                                 group="Boolean"/>
    </enums>

    <enums namespace="EGL" group="SpecialNumbers" comment="Tokens whose value is meaningful in itself: wildcards, null handles, infinite timeout">
        <enum value="EGL_CAST(EGLint,-1)"                   name="EGL_DONT_CARE"       group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLint,-1)"                   name="EGL_UNKNOWN"         group="SpecialNumbers"/>
        <enum value="10000"                                 name="EGL_DISPLAY_SCALING" group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLNativeDisplayType,0)"      name="EGL_DEFAULT_DISPLAY" group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLDisplay,0)"                name="EGL_NO_DISPLAY"      group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLContext,0)"                name="EGL_NO_CONTEXT"      group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLSurface,0)"                name="EGL_NO_SURFACE"      group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLSync,0)"                   name="EGL_NO_SYNC"         group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLImage,0)"                  name="EGL_NO_IMAGE"        group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLConfig,0)"                 name="EGL_NO_CONFIG_KHR"   group="SpecialNumbers"/>
        <enum value="EGL_CAST(EGLDeviceEXT,0)"              name="EGL_NO_DEVICE_EXT"   group="SpecialNumbers"/>
        <enum value="0xFFFFFFFFFFFFFFFF" type="ull"         name="EGL_FOREVER"         group="SpecialNumbers" comment="EGLTime timeout for eglClientWaitSync"/>
    </enums>

    <enums namespace="EGL" group="SurfaceTypeMask" type="bitmask" comment="EGL_SURFACE_TYPE bits">
        <enum value="0x0001"        name="EGL_PBUFFER_BIT"                          group="SurfaceTypeMask"/>
        <enum value="0x0002"        name="EGL_PIXMAP_BIT"                           group="SurfaceTypeMask"/>
        <enum value="0x0004"        name="EGL_WINDOW_BIT"                           group="SurfaceTypeMask"/>
        <enum value="0x0020"        name="EGL_VG_COLORSPACE_LINEAR_BIT"             group="SurfaceTypeMask"/>
        <enum value="0x0040"        name="EGL_VG_ALPHA_FORMAT_PRE_BIT"              group="SurfaceTypeMask"/>
        <enum value="0x0200"        name="EGL_MULTISAMPLE_RESOLVE_BOX_BIT"          group="SurfaceTypeMask"/>
        <enum value="0x0400"        name="EGL_SWAP_BEHAVIOR_PRESERVED_BIT"          group="SurfaceTypeMask"/>
    </enums>

    <enums namespace="EGL" group="RenderableTypeMask" type="bitmask" comment="EGL_RENDERABLE_TYPE and EGL_CONFORMANT bits">
        <enum value="0x0001"        name="EGL_OPENGL_ES_BIT"                        group="RenderableTypeMask"/>
        <enum value="0x0002"        name="EGL_OPENVG_BIT"                           group="RenderableTypeMask"/>
        <enum value="0x0004"        name="EGL_OPENGL_ES2_BIT"                       group="RenderableTypeMask"/>
        <enum value="0x0008"        name="EGL_OPENGL_BIT"                           group="RenderableTypeMask"/>
        <enum value="0x00000040"    name="EGL_OPENGL_ES3_BIT"                       group="RenderableTypeMask"/>
        <enum value="0x00000040"    name="EGL_OPENGL_ES3_BIT_KHR"                   group="RenderableTypeMask"/>
    </enums>

    <enums namespace="EGL" group="ContextFlagsMask" type="bitmask" comment="EGL_CONTEXT_FLAGS_KHR bits">
        <enum value="0x00000001"    name="EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR"         group="ContextFlagsMask"/>
        <enum value="0x00000002"    name="EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR" group="ContextFlagsMask"/>
        <enum value="0x00000004"    name="EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR" group="ContextFlagsMask"/>
    </enums>

    <enums namespace="EGL" group="ContextProfileMask" type="bitmask" comment="EGL_CONTEXT_OPENGL_PROFILE_MASK bits">
        <enum value="0x00000001"    name="EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT"      group="ContextProfileMask"/>
        <enum value="0x00000002"    name="EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT" group="ContextProfileMask"/>
        <enum value="0x00000001"    name="EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR"  group="ContextProfileMask"/>
        <enum value="0x00000002"    name="EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT_KHR" group="ContextProfileMask"/>
    </enums>

    <enums namespace="EGL" group="SyncFlagsMask" type="bitmask" comment="eglClientWaitSync flags">
        <enum value="0x0001"        name="EGL_SYNC_FLUSH_COMMANDS_BIT"              group="SyncFlagsMask"/>
    </enums>

    <enums namespace="EGL" group="ErrorCode" comment="Returned by eglGetError">
        <enum value="0x3000"        name="EGL_SUCCESS"                              group="ErrorCode"/>
        <enum value="0x3001"        name="EGL_NOT_INITIALIZED"                      group="ErrorCode"/>
        <enum value="0x3002"        name="EGL_BAD_ACCESS"                           group="ErrorCode"/>
        <enum value="0x3003"        name="EGL_BAD_ALLOC"                            group="ErrorCode"/>
        <enum value="0x3004"        name="EGL_BAD_ATTRIBUTE"                        group="ErrorCode"/>
        <enum value="0x3005"        name="EGL_BAD_CONFIG"                           group="ErrorCode"/>
        <enum value="0x3006"        name="EGL_BAD_CONTEXT"                          group="ErrorCode"/>
        <enum value="0x3007"        name="EGL_BAD_CURRENT_SURFACE"                  group="ErrorCode"/>
        <enum value="0x3008"        name="EGL_BAD_DISPLAY"                          group="ErrorCode"/>
        <enum value="0x3009"        name="EGL_BAD_MATCH"                            group="ErrorCode"/>
        <enum value="0x300A"        name="EGL_BAD_NATIVE_PIXMAP"                    group="ErrorCode"/>
        <enum value="0x300B"        name="EGL_BAD_NATIVE_WINDOW"                    group="ErrorCode"/>
        <enum value="0x300C"        name="EGL_BAD_PARAMETER"                        group="ErrorCode"/>
        <enum value="0x300D"        name="EGL_BAD_SURFACE"                          group="ErrorCode"/>
        <enum value="0x300E"        name="EGL_CONTEXT_LOST"                         group="ErrorCode"/>
        <enum value="0x321B"        name="EGL_BAD_STREAM_KHR"                       group="ErrorCode"/>
        <enum value="0x321C"        name="EGL_BAD_STATE_KHR"                        group="ErrorCode"/>
        <enum value="0x322B"        name="EGL_BAD_DEVICE_EXT"                       group="ErrorCode"/>
        <enum value="0x322D"        name="EGL_BAD_OUTPUT_LAYER_EXT"                 group="ErrorCode"/>
        <enum value="0x322E"        name="EGL_BAD_OUTPUT_PORT_EXT"                  group="ErrorCode"/>
    </enums>

    <enums namespace="EGL" group="ConfigAttribute" comment="Frame buffer configuration attributes (eglChooseConfig, eglGetConfigAttrib)">
        <enum value="0x3020"        name="EGL_BUFFER_SIZE"                          group="ConfigAttribute"/>
        <enum value="0x3021"        name="EGL_ALPHA_SIZE"                           group="ConfigAttribute"/>
        <enum value="0x3022"        name="EGL_BLUE_SIZE"                            group="ConfigAttribute"/>
        <enum value="0x3023"        name="EGL_GREEN_SIZE"                           group="ConfigAttribute"/>
        <enum value="0x3024"        name="EGL_RED_SIZE"                             group="ConfigAttribute"/>
        <enum value="0x3025"        name="EGL_DEPTH_SIZE"                           group="ConfigAttribute"/>
        <enum value="0x3026"        name="EGL_STENCIL_SIZE"                         group="ConfigAttribute"/>
        <enum value="0x3027"        name="EGL_CONFIG_CAVEAT"                        group="ConfigAttribute"/>
        <enum value="0x3028"        name="EGL_CONFIG_ID"                            group="ConfigAttribute,SurfaceAttribute,ContextAttribute"/>
        <enum value="0x3029"        name="EGL_LEVEL"                                group="ConfigAttribute"/>
        <enum value="0x302A"        name="EGL_MAX_PBUFFER_HEIGHT"                   group="ConfigAttribute"/>
        <enum value="0x302B"        name="EGL_MAX_PBUFFER_PIXELS"                   group="ConfigAttribute"/>
        <enum value="0x302C"        name="EGL_MAX_PBUFFER_WIDTH"                    group="ConfigAttribute"/>
        <enum value="0x302D"        name="EGL_NATIVE_RENDERABLE"                    group="ConfigAttribute"/>
        <enum value="0x302E"        name="EGL_NATIVE_VISUAL_ID"                     group="ConfigAttribute"/>
        <enum value="0x302F"        name="EGL_NATIVE_VISUAL_TYPE"                   group="ConfigAttribute"/>
        <enum value="0x3031"        name="EGL_SAMPLES"                              group="ConfigAttribute"/>
        <enum value="0x3032"        name="EGL_SAMPLE_BUFFERS"                       group="ConfigAttribute"/>
        <enum value="0x3033"        name="EGL_SURFACE_TYPE"                         group="ConfigAttribute"/>
        <enum value="0x3034"        name="EGL_TRANSPARENT_TYPE"                     group="ConfigAttribute"/>
        <enum value="0x3035"        name="EGL_TRANSPARENT_BLUE_VALUE"               group="ConfigAttribute"/>
        <enum value="0x3036"        name="EGL_TRANSPARENT_GREEN_VALUE"              group="ConfigAttribute"/>
        <enum value="0x3037"        name="EGL_TRANSPARENT_RED_VALUE"                group="ConfigAttribute"/>
        <enum value="0x3038"        name="EGL_NONE"                                 group="ConfigAttribute,SurfaceAttribute,ContextAttribute,SyncAttribute,ImageAttribute,PlatformDisplayAttribute,ConfigCaveat,TransparentType" comment="Attribute list terminator, and the 'none' value of several attributes"/>
        <enum value="0x3039"        name="EGL_BIND_TO_TEXTURE_RGB"                  group="ConfigAttribute"/>
        <enum value="0x303A"        name="EGL_BIND_TO_TEXTURE_RGBA"                 group="ConfigAttribute"/>
        <enum value="0x303B"        name="EGL_MIN_SWAP_INTERVAL"                    group="ConfigAttribute"/>
        <enum value="0x303C"        name="EGL_MAX_SWAP_INTERVAL"                    group="ConfigAttribute"/>
        <enum value="0x303D"        name="EGL_LUMINANCE_SIZE"                       group="ConfigAttribute"/>
        <enum value="0x303E"        name="EGL_ALPHA_MASK_SIZE"                      group="ConfigAttribute"/>
        <enum value="0x303F"        name="EGL_COLOR_BUFFER_TYPE"                    group="ConfigAttribute"/>
        <enum value="0x3040"        name="EGL_RENDERABLE_TYPE"                      group="ConfigAttribute"/>
        <enum value="0x3041"        name="EGL_MATCH_NATIVE_PIXMAP"                  group="ConfigAttribute"/>
        <enum value="0x3042"        name="EGL_CONFORMANT"                           group="ConfigAttribute"/>
    </enums>

    <enums namespace="EGL" group="ConfigCaveat" comment="Values of config attributes">
        <enum value="0x3050"        name="EGL_SLOW_CONFIG"                          group="ConfigCaveat"/>
        <enum value="0x3051"        name="EGL_NON_CONFORMANT_CONFIG"                group="ConfigCaveat"/>
        <enum value="0x3052"        name="EGL_TRANSPARENT_RGB"                      group="TransparentType"/>
        <enum value="0x308E"        name="EGL_RGB_BUFFER"                           group="ColorBufferType"/>
        <enum value="0x308F"        name="EGL_LUMINANCE_BUFFER"                     group="ColorBufferType"/>
    </enums>

    <enums namespace="EGL" group="StringName" comment="eglQueryString and eglQueryDeviceStringEXT names">
        <enum value="0x3053"        name="EGL_VENDOR"                               group="StringName"/>
        <enum value="0x3054"        name="EGL_VERSION"                              group="StringName"/>
        <enum value="0x3055"        name="EGL_EXTENSIONS"                           group="StringName,DeviceStringName"/>
        <enum value="0x308D"        name="EGL_CLIENT_APIS"                          group="StringName"/>
        <enum value="0x3233"        name="EGL_DRM_DEVICE_FILE_EXT"                  group="DeviceStringName"/>
    </enums>

    <enums namespace="EGL" group="SurfaceAttribute" comment="Surface attributes (eglCreate*Surface attribute lists, eglQuerySurface, eglSurfaceAttrib)">
        <enum value="0x3056"        name="EGL_HEIGHT"                               group="SurfaceAttribute"/>
        <enum value="0x3057"        name="EGL_WIDTH"                                group="SurfaceAttribute"/>
        <enum value="0x3058"        name="EGL_LARGEST_PBUFFER"                      group="SurfaceAttribute"/>
        <enum value="0x3080"        name="EGL_TEXTURE_FORMAT"                       group="SurfaceAttribute"/>
        <enum value="0x3081"        name="EGL_TEXTURE_TARGET"                       group="SurfaceAttribute"/>
        <enum value="0x3082"        name="EGL_MIPMAP_TEXTURE"                       group="SurfaceAttribute"/>
        <enum value="0x3083"        name="EGL_MIPMAP_LEVEL"                         group="SurfaceAttribute"/>
        <enum value="0x3086"        name="EGL_RENDER_BUFFER"                        group="SurfaceAttribute,ContextAttribute"/>
        <enum value="0x3087"        name="EGL_VG_COLORSPACE"                        group="SurfaceAttribute"/>
        <enum value="0x3087"        name="EGL_COLORSPACE"                           group="SurfaceAttribute"/>
        <enum value="0x3088"        name="EGL_VG_ALPHA_FORMAT"                      group="SurfaceAttribute"/>
        <enum value="0x3088"        name="EGL_ALPHA_FORMAT"                         group="SurfaceAttribute"/>
        <enum value="0x3090"        name="EGL_HORIZONTAL_RESOLUTION"                group="SurfaceAttribute"/>
        <enum value="0x3091"        name="EGL_VERTICAL_RESOLUTION"                  group="SurfaceAttribute"/>
        <enum value="0x3092"        name="EGL_PIXEL_ASPECT_RATIO"                   group="SurfaceAttribute"/>
        <enum value="0x3093"        name="EGL_SWAP_BEHAVIOR"                        group="SurfaceAttribute"/>
        <enum value="0x3099"        name="EGL_MULTISAMPLE_RESOLVE"                  group="SurfaceAttribute"/>
        <enum value="0x309D"        name="EGL_GL_COLORSPACE"                        group="SurfaceAttribute"/>
    </enums>

    <enums namespace="EGL" group="SurfaceAttributeValue" comment="Values of surface attributes">
        <enum value="0x305C"        name="EGL_NO_TEXTURE"                           group="TextureFormat,TextureTarget"/>
        <enum value="0x305D"        name="EGL_TEXTURE_RGB"                          group="TextureFormat"/>
        <enum value="0x305E"        name="EGL_TEXTURE_RGBA"                         group="TextureFormat"/>
        <enum value="0x305F"        name="EGL_TEXTURE_2D"                           group="TextureTarget"/>
        <enum value="0x3084"        name="EGL_BACK_BUFFER"                          group="RenderBuffer,TextureBuffer"/>
        <enum value="0x3085"        name="EGL_SINGLE_BUFFER"                        group="RenderBuffer"/>
        <enum value="0x3089"        name="EGL_VG_COLORSPACE_sRGB"                   group="Colorspace"/>
        <enum value="0x3089"        name="EGL_COLORSPACE_sRGB"                      group="Colorspace"/>
        <enum value="0x3089"        name="EGL_GL_COLORSPACE_SRGB"                   group="Colorspace"/>
        <enum value="0x308A"        name="EGL_VG_COLORSPACE_LINEAR"                 group="Colorspace"/>
        <enum value="0x308A"        name="EGL_COLORSPACE_LINEAR"                    group="Colorspace"/>
        <enum value="0x308A"        name="EGL_GL_COLORSPACE_LINEAR"                 group="Colorspace"/>
        <enum value="0x308B"        name="EGL_VG_ALPHA_FORMAT_NONPRE"               group="AlphaFormat"/>
        <enum value="0x308B"        name="EGL_ALPHA_FORMAT_NONPRE"                  group="AlphaFormat"/>
        <enum value="0x308C"        name="EGL_VG_ALPHA_FORMAT_PRE"                  group="AlphaFormat"/>
        <enum value="0x308C"        name="EGL_ALPHA_FORMAT_PRE"                     group="AlphaFormat"/>
        <enum value="0x3094"        name="EGL_BUFFER_PRESERVED"                     group="SwapBehavior"/>
        <enum value="0x3095"        name="EGL_BUFFER_DESTROYED"                     group="SwapBehavior"/>
        <enum value="0x309A"        name="EGL_MULTISAMPLE_RESOLVE_DEFAULT"          group="MultisampleResolve"/>
        <enum value="0x309B"        name="EGL_MULTISAMPLE_RESOLVE_BOX"              group="MultisampleResolve"/>
    </enums>

    <enums namespace="EGL" group="ReadDraw" comment="eglGetCurrentSurface selector">
        <enum value="0x3059"        name="EGL_DRAW"                                 group="ReadDraw"/>
        <enum value="0x305A"        name="EGL_READ"                                 group="ReadDraw"/>
    </enums>

    <enums namespace="EGL" group="NativeEngine" comment="eglWaitNative engine">
        <enum value="0x305B"        name="EGL_CORE_NATIVE_ENGINE"                   group="NativeEngine"/>
    </enums>

    <enums namespace="EGL" group="ClientBufferType" comment="eglCreatePbufferFromClientBuffer buffer types">
        <enum value="0x3096"        name="EGL_OPENVG_IMAGE"                         group="ClientBufferType"/>
    </enums>

    <enums namespace="EGL" group="RenderingAPI" comment="eglBindAPI / eglQueryAPI, and values of EGL_CONTEXT_CLIENT_TYPE">
        <enum value="0x30A0"        name="EGL_OPENGL_ES_API"                        group="RenderingAPI"/>
        <enum value="0x30A1"        name="EGL_OPENVG_API"                           group="RenderingAPI"/>
        <enum value="0x30A2"        name="EGL_OPENGL_API"                           group="RenderingAPI"/>
    </enums>

    <enums namespace="EGL" group="ContextAttribute" comment="Context attributes (eglCreateContext attribute lists, eglQueryContext)">
        <enum value="0x3097"        name="EGL_CONTEXT_CLIENT_TYPE"                  group="ContextAttribute"/>
        <enum value="0x3098"        name="EGL_CONTEXT_CLIENT_VERSION"               group="ContextAttribute"/>
        <enum value="0x3098"        name="EGL_CONTEXT_MAJOR_VERSION"                group="ContextAttribute"/>
        <enum value="0x3098"        name="EGL_CONTEXT_MAJOR_VERSION_KHR"            group="ContextAttribute"/>
        <enum value="0x30FB"        name="EGL_CONTEXT_MINOR_VERSION"                group="ContextAttribute"/>
        <enum value="0x30FB"        name="EGL_CONTEXT_MINOR_VERSION_KHR"            group="ContextAttribute"/>
        <enum value="0x30FC"        name="EGL_CONTEXT_FLAGS_KHR"                    group="ContextAttribute"/>
        <enum value="0x30FD"        name="EGL_CONTEXT_OPENGL_PROFILE_MASK"          group="ContextAttribute"/>
        <enum value="0x30FD"        name="EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR"      group="ContextAttribute"/>
        <enum value="0x31B0"        name="EGL_CONTEXT_OPENGL_DEBUG"                 group="ContextAttribute"/>
        <enum value="0x31B1"        name="EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE"    group="ContextAttribute"/>
        <enum value="0x31B2"        name="EGL_CONTEXT_OPENGL_ROBUST_ACCESS"         group="ContextAttribute"/>
        <enum value="0x31BD"        name="EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY" group="ContextAttribute"/>
        <enum value="0x31BD"        name="EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY_KHR" group="ContextAttribute"/>
    </enums>

    <enums namespace="EGL" group="ResetNotificationStrategy" comment="Values of EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY">
        <enum value="0x31BE"        name="EGL_NO_RESET_NOTIFICATION"                group="ResetNotificationStrategy"/>
        <enum value="0x31BE"        name="EGL_NO_RESET_NOTIFICATION_KHR"            group="ResetNotificationStrategy"/>
        <enum value="0x31BF"        name="EGL_LOSE_CONTEXT_ON_RESET"                group="ResetNotificationStrategy"/>
        <enum value="0x31BF"        name="EGL_LOSE_CONTEXT_ON_RESET_KHR"            group="ResetNotificationStrategy"/>
    </enums>

    <enums namespace="EGL" group="SyncAttribute" comment="Sync objects (EGL 1.5)">
        <enum value="0x309C"        name="EGL_CL_EVENT_HANDLE"                      group="SyncAttribute"/>
        <enum value="0x30F0"        name="EGL_SYNC_PRIOR_COMMANDS_COMPLETE"         group="SyncCondition"/>
        <enum value="0x30F1"        name="EGL_SYNC_STATUS"                          group="SyncAttribute"/>
        <enum value="0x30F2"        name="EGL_SIGNALED"                             group="SyncStatus"/>
        <enum value="0x30F3"        name="EGL_UNSIGNALED"                           group="SyncStatus"/>
        <enum value="0x30F5"        name="EGL_TIMEOUT_EXPIRED"                      group="ClientWaitSyncResult"/>
        <enum value="0x30F6"        name="EGL_CONDITION_SATISFIED"                  group="ClientWaitSyncResult"/>
        <enum value="0x30F7"        name="EGL_SYNC_TYPE"                            group="SyncAttribute"/>
        <enum value="0x30F8"        name="EGL_SYNC_CONDITION"                       group="SyncAttribute"/>
        <enum value="0x30F9"        name="EGL_SYNC_FENCE"                           group="SyncType"/>
        <enum value="0x30FE"        name="EGL_SYNC_CL_EVENT"                        group="SyncType"/>
        <enum value="0x30FF"        name="EGL_SYNC_CL_EVENT_COMPLETE"               group="SyncCondition"/>
    </enums>

    <enums namespace="EGL" group="ImageTarget" comment="Images (EGL 1.5): eglCreateImage targets and attributes">
        <enum value="0x30B1"        name="EGL_GL_TEXTURE_2D"                        group="ImageTarget"/>
        <enum value="0x30B2"        name="EGL_GL_TEXTURE_3D"                        group="ImageTarget"/>
        <enum value="0x30B3"        name="EGL_GL_TEXTURE_CUBE_MAP_POSITIVE_X"       group="ImageTarget"/>
        <enum value="0x30B4"        name="EGL_GL_TEXTURE_CUBE_MAP_NEGATIVE_X"       group="ImageTarget"/>
        <enum value="0x30B5"        name="EGL_GL_TEXTURE_CUBE_MAP_POSITIVE_Y"       group="ImageTarget"/>
        <enum value="0x30B6"        name="EGL_GL_TEXTURE_CUBE_MAP_NEGATIVE_Y"       group="ImageTarget"/>
        <enum value="0x30B7"        name="EGL_GL_TEXTURE_CUBE_MAP_POSITIVE_Z"       group="ImageTarget"/>
        <enum value="0x30B8"        name="EGL_GL_TEXTURE_CUBE_MAP_NEGATIVE_Z"       group="ImageTarget"/>
        <enum value="0x30B9"        name="EGL_GL_RENDERBUFFER"                      group="ImageTarget"/>
        <enum value="0x30BC"        name="EGL_GL_TEXTURE_LEVEL"                     group="ImageAttribute"/>
        <enum value="0x30BD"        name="EGL_GL_TEXTURE_ZOFFSET"                   group="ImageAttribute"/>
        <enum value="0x30D2"        name="EGL_IMAGE_PRESERVED"                      group="ImageAttribute"/>
    </enums>

    <enums namespace="EGL" group="Platform" comment="eglGetPlatformDisplay platforms and their display attributes">
        <enum value="0x313F"        name="EGL_PLATFORM_DEVICE_EXT"                  group="Platform"/>
        <enum value="0x3141"        name="EGL_PLATFORM_ANDROID_KHR"                 group="Platform"/>
        <enum value="0x31D5"        name="EGL_PLATFORM_X11_KHR"                     group="Platform"/>
        <enum value="0x31D5"        name="EGL_PLATFORM_X11_EXT"                     group="Platform"/>
        <enum value="0x31D6"        name="EGL_PLATFORM_X11_SCREEN_KHR"              group="PlatformDisplayAttribute"/>
        <enum value="0x31D6"        name="EGL_PLATFORM_X11_SCREEN_EXT"              group="PlatformDisplayAttribute"/>
        <enum value="0x31D7"        name="EGL_PLATFORM_GBM_KHR"                     group="Platform"/>
        <enum value="0x31D7"        name="EGL_PLATFORM_GBM_MESA"                    group="Platform"/>
        <enum value="0x31D8"        name="EGL_PLATFORM_WAYLAND_KHR"                 group="Platform"/>
        <enum value="0x31D8"        name="EGL_PLATFORM_WAYLAND_EXT"                 group="Platform"/>
        <enum value="0x31DC"        name="EGL_PLATFORM_XCB_EXT"                     group="Platform"/>
        <enum value="0x31DE"        name="EGL_PLATFORM_XCB_SCREEN_EXT"              group="PlatformDisplayAttribute"/>
        <enum value="0x31DD"        name="EGL_PLATFORM_SURFACELESS_MESA"            group="Platform"/>
        <enum value="0x333C"        name="EGL_DRM_MASTER_FD_EXT"                    group="PlatformDisplayAttribute" comment="Attribute for EGL_PLATFORM_DEVICE_EXT displays"/>
    </enums>

    <enums namespace="EGL" group="DisplayAttribute" comment="eglQueryDisplayAttribEXT attributes">
        <enum value="0x322C"        name="EGL_DEVICE_EXT"                           group="DisplayAttribute"/>
    </enums>

    <!-- SECTION: commands. Attribute lists (len="attrib_list") are
         terminated by EGL_NONE. -->
    <commands namespace="EGL">
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglBindAPI</name></proto>
            <param group="RenderingAPI"><ptype>EGLenum</ptype> <name>api</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglBindTexImage</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>surface</name></param>
            <param group="TextureBuffer"><ptype>EGLint</ptype> <name>buffer</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglChooseConfig</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param group="ConfigAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
            <param len="config_size"><ptype>EGLConfig</ptype> *<name>configs</name></param>
            <param><ptype>EGLint</ptype> <name>config_size</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>num_config</name></param>
        </command>
        <command>
            <proto group="ClientWaitSyncResult"><ptype>EGLint</ptype> <name>eglClientWaitSync</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSync</ptype> <name>sync</name></param>
            <param group="SyncFlagsMask"><ptype>EGLint</ptype> <name>flags</name></param>
            <param><ptype>EGLTime</ptype> <name>timeout</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglCopyBuffers</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>surface</name></param>
            <param><ptype>EGLNativePixmapType</ptype> <name>target</name></param>
        </command>
        <command>
            <proto><ptype>EGLContext</ptype> <name>eglCreateContext</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param><ptype>EGLContext</ptype> <name>share_context</name></param>
            <param group="ContextAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLImage</ptype> <name>eglCreateImage</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLContext</ptype> <name>ctx</name></param>
            <param group="ImageTarget"><ptype>EGLenum</ptype> <name>target</name></param>
            <param><ptype>EGLClientBuffer</ptype> <name>buffer</name></param>
            <param group="ImageAttribute" len="attrib_list">const <ptype>EGLAttrib</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreatePbufferFromClientBuffer</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param group="ClientBufferType"><ptype>EGLenum</ptype> <name>buftype</name></param>
            <param><ptype>EGLClientBuffer</ptype> <name>buffer</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreatePbufferSurface</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreatePixmapSurface</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param><ptype>EGLNativePixmapType</ptype> <name>pixmap</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreatePlatformPixmapSurface</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param>void *<name>native_pixmap</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLAttrib</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreatePlatformPixmapSurfaceEXT</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param>void *<name>native_pixmap</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreatePlatformWindowSurface</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param>void *<name>native_window</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLAttrib</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreatePlatformWindowSurfaceEXT</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param>void *<name>native_window</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSync</ptype> <name>eglCreateSync</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param group="SyncType"><ptype>EGLenum</ptype> <name>type</name></param>
            <param group="SyncAttribute" len="attrib_list">const <ptype>EGLAttrib</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglCreateWindowSurface</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param><ptype>EGLNativeWindowType</ptype> <name>win</name></param>
            <param group="SurfaceAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglDestroyContext</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLContext</ptype> <name>ctx</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglDestroyImage</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLImage</ptype> <name>image</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglDestroySurface</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>surface</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglDestroySync</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSync</ptype> <name>sync</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglGetConfigAttrib</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLConfig</ptype> <name>config</name></param>
            <param group="ConfigAttribute"><ptype>EGLint</ptype> <name>attribute</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>value</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglGetConfigs</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param len="config_size"><ptype>EGLConfig</ptype> *<name>configs</name></param>
            <param><ptype>EGLint</ptype> <name>config_size</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>num_config</name></param>
        </command>
        <command>
            <proto><ptype>EGLContext</ptype> <name>eglGetCurrentContext</name></proto>
        </command>
        <command>
            <proto><ptype>EGLDisplay</ptype> <name>eglGetCurrentDisplay</name></proto>
        </command>
        <command>
            <proto><ptype>EGLSurface</ptype> <name>eglGetCurrentSurface</name></proto>
            <param group="ReadDraw"><ptype>EGLint</ptype> <name>readdraw</name></param>
        </command>
        <command>
            <proto><ptype>EGLDisplay</ptype> <name>eglGetDisplay</name></proto>
            <param><ptype>EGLNativeDisplayType</ptype> <name>display_id</name></param>
        </command>
        <command>
            <proto group="ErrorCode"><ptype>EGLint</ptype> <name>eglGetError</name></proto>
        </command>
        <command>
            <proto><ptype>EGLDisplay</ptype> <name>eglGetPlatformDisplay</name></proto>
            <param group="Platform"><ptype>EGLenum</ptype> <name>platform</name></param>
            <param>void *<name>native_display</name></param>
            <param group="PlatformDisplayAttribute" len="attrib_list">const <ptype>EGLAttrib</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>EGLDisplay</ptype> <name>eglGetPlatformDisplayEXT</name></proto>
            <param group="Platform"><ptype>EGLenum</ptype> <name>platform</name></param>
            <param>void *<name>native_display</name></param>
            <param group="PlatformDisplayAttribute" len="attrib_list">const <ptype>EGLint</ptype> *<name>attrib_list</name></param>
        </command>
        <command>
            <proto><ptype>__eglMustCastToProperFunctionPointerType</ptype> <name>eglGetProcAddress</name></proto>
            <param>const char *<name>procname</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglGetSyncAttrib</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSync</ptype> <name>sync</name></param>
            <param group="SyncAttribute"><ptype>EGLint</ptype> <name>attribute</name></param>
            <param len="1"><ptype>EGLAttrib</ptype> *<name>value</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglInitialize</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>major</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>minor</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglMakeCurrent</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>draw</name></param>
            <param><ptype>EGLSurface</ptype> <name>read</name></param>
            <param><ptype>EGLContext</ptype> <name>ctx</name></param>
        </command>
        <command>
            <proto group="RenderingAPI"><ptype>EGLenum</ptype> <name>eglQueryAPI</name></proto>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglQueryContext</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLContext</ptype> <name>ctx</name></param>
            <param group="ContextAttribute"><ptype>EGLint</ptype> <name>attribute</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>value</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglQueryDeviceAttribEXT</name></proto>
            <param><ptype>EGLDeviceEXT</ptype> <name>device</name></param>
            <param><ptype>EGLint</ptype> <name>attribute</name></param>
            <param len="1"><ptype>EGLAttrib</ptype> *<name>value</name></param>
        </command>
        <command>
            <proto>const char *<name>eglQueryDeviceStringEXT</name></proto>
            <param><ptype>EGLDeviceEXT</ptype> <name>device</name></param>
            <param group="DeviceStringName"><ptype>EGLint</ptype> <name>name</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglQueryDevicesEXT</name></proto>
            <param><ptype>EGLint</ptype> <name>max_devices</name></param>
            <param len="max_devices"><ptype>EGLDeviceEXT</ptype> *<name>devices</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>num_devices</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglQueryDisplayAttribEXT</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param group="DisplayAttribute"><ptype>EGLint</ptype> <name>attribute</name></param>
            <param len="1"><ptype>EGLAttrib</ptype> *<name>value</name></param>
        </command>
        <command>
            <proto>const char *<name>eglQueryString</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param group="StringName"><ptype>EGLint</ptype> <name>name</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglQuerySurface</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>surface</name></param>
            <param group="SurfaceAttribute"><ptype>EGLint</ptype> <name>attribute</name></param>
            <param len="1"><ptype>EGLint</ptype> *<name>value</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglReleaseTexImage</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>surface</name></param>
            <param group="TextureBuffer"><ptype>EGLint</ptype> <name>buffer</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglReleaseThread</name></proto>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglSurfaceAttrib</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>surface</name></param>
            <param group="SurfaceAttribute"><ptype>EGLint</ptype> <name>attribute</name></param>
            <param><ptype>EGLint</ptype> <name>value</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglSwapBuffers</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSurface</ptype> <name>surface</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglSwapInterval</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLint</ptype> <name>interval</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglTerminate</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglWaitClient</name></proto>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglWaitGL</name></proto>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglWaitNative</name></proto>
            <param group="NativeEngine"><ptype>EGLint</ptype> <name>engine</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>EGLBoolean</ptype> <name>eglWaitSync</name></proto>
            <param><ptype>EGLDisplay</ptype> <name>dpy</name></param>
            <param><ptype>EGLSync</ptype> <name>sync</name></param>
            <param comment="Must be zero"><ptype>EGLint</ptype> <name>flags</name></param>
        </command>
    </commands>

    <!-- SECTION: core versions. Each lists only what that version added. -->
    <feature api="egl" name="EGL_VERSION_1_0" number="1.0">
        <require>
            <type name="eglplatform"/>
            <type name="EGLBoolean"/>
            <type name="EGLint"/>
            <type name="EGLDisplay"/>
            <type name="EGLConfig"/>
            <type name="EGLSurface"/>
            <type name="EGLContext"/>
            <type name="EGLNativeDisplayType"/>
            <type name="EGLNativeWindowType"/>
            <type name="EGLNativePixmapType"/>
            <type name="__eglMustCastToProperFunctionPointerType"/>
        </require>
        <require comment="Enumerants">
            <enum name="EGL_ALPHA_SIZE"/>
            <enum name="EGL_BAD_ACCESS"/>
            <enum name="EGL_BAD_ALLOC"/>
            <enum name="EGL_BAD_ATTRIBUTE"/>
            <enum name="EGL_BAD_CONFIG"/>
            <enum name="EGL_BAD_CONTEXT"/>
            <enum name="EGL_BAD_CURRENT_SURFACE"/>
            <enum name="EGL_BAD_DISPLAY"/>
            <enum name="EGL_BAD_MATCH"/>
            <enum name="EGL_BAD_NATIVE_PIXMAP"/>
            <enum name="EGL_BAD_NATIVE_WINDOW"/>
            <enum name="EGL_BAD_PARAMETER"/>
            <enum name="EGL_BAD_SURFACE"/>
            <enum name="EGL_BLUE_SIZE"/>
            <enum name="EGL_BUFFER_SIZE"/>
            <enum name="EGL_CONFIG_CAVEAT"/>
            <enum name="EGL_CONFIG_ID"/>
            <enum name="EGL_CORE_NATIVE_ENGINE"/>
            <enum name="EGL_DEPTH_SIZE"/>
            <enum name="EGL_DONT_CARE"/>
            <enum name="EGL_DRAW"/>
            <enum name="EGL_EXTENSIONS"/>
            <enum name="EGL_FALSE"/>
            <enum name="EGL_GREEN_SIZE"/>
            <enum name="EGL_HEIGHT"/>
            <enum name="EGL_LARGEST_PBUFFER"/>
            <enum name="EGL_LEVEL"/>
            <enum name="EGL_MAX_PBUFFER_HEIGHT"/>
            <enum name="EGL_MAX_PBUFFER_PIXELS"/>
            <enum name="EGL_MAX_PBUFFER_WIDTH"/>
            <enum name="EGL_NATIVE_RENDERABLE"/>
            <enum name="EGL_NATIVE_VISUAL_ID"/>
            <enum name="EGL_NATIVE_VISUAL_TYPE"/>
            <enum name="EGL_NONE"/>
            <enum name="EGL_NON_CONFORMANT_CONFIG"/>
            <enum name="EGL_NOT_INITIALIZED"/>
            <enum name="EGL_NO_CONTEXT"/>
            <enum name="EGL_NO_DISPLAY"/>
            <enum name="EGL_NO_SURFACE"/>
            <enum name="EGL_PBUFFER_BIT"/>
            <enum name="EGL_PIXMAP_BIT"/>
            <enum name="EGL_READ"/>
            <enum name="EGL_RED_SIZE"/>
            <enum name="EGL_SAMPLES"/>
            <enum name="EGL_SAMPLE_BUFFERS"/>
            <enum name="EGL_SLOW_CONFIG"/>
            <enum name="EGL_STENCIL_SIZE"/>
            <enum name="EGL_SUCCESS"/>
            <enum name="EGL_SURFACE_TYPE"/>
            <enum name="EGL_TRANSPARENT_BLUE_VALUE"/>
            <enum name="EGL_TRANSPARENT_GREEN_VALUE"/>
            <enum name="EGL_TRANSPARENT_RED_VALUE"/>
            <enum name="EGL_TRANSPARENT_RGB"/>
            <enum name="EGL_TRANSPARENT_TYPE"/>
            <enum name="EGL_TRUE"/>
            <enum name="EGL_VENDOR"/>
            <enum name="EGL_VERSION"/>
            <enum name="EGL_WIDTH"/>
            <enum name="EGL_WINDOW_BIT"/>
        </require>
        <require comment="Commands">
            <command name="eglChooseConfig"/>
            <command name="eglCopyBuffers"/>
            <command name="eglCreateContext"/>
            <command name="eglCreatePbufferSurface"/>
            <command name="eglCreatePixmapSurface"/>
            <command name="eglCreateWindowSurface"/>
            <command name="eglDestroyContext"/>
            <command name="eglDestroySurface"/>
            <command name="eglGetConfigAttrib"/>
            <command name="eglGetConfigs"/>
            <command name="eglGetCurrentDisplay"/>
            <command name="eglGetCurrentSurface"/>
            <command name="eglGetDisplay"/>
            <command name="eglGetError"/>
            <command name="eglGetProcAddress"/>
            <command name="eglInitialize"/>
            <command name="eglMakeCurrent"/>
            <command name="eglQueryContext"/>
            <command name="eglQueryString"/>
            <command name="eglQuerySurface"/>
            <command name="eglSwapBuffers"/>
            <command name="eglTerminate"/>
            <command name="eglWaitGL"/>
            <command name="eglWaitNative"/>
        </require>
    </feature>

    <feature api="egl" name="EGL_VERSION_1_1" number="1.1">
        <require>
            <enum name="EGL_BACK_BUFFER"/>
            <enum name="EGL_BIND_TO_TEXTURE_RGB"/>
            <enum name="EGL_BIND_TO_TEXTURE_RGBA"/>
            <enum name="EGL_CONTEXT_LOST"/>
            <enum name="EGL_MIN_SWAP_INTERVAL"/>
            <enum name="EGL_MAX_SWAP_INTERVAL"/>
            <enum name="EGL_MIPMAP_TEXTURE"/>
            <enum name="EGL_MIPMAP_LEVEL"/>
            <enum name="EGL_NO_TEXTURE"/>
            <enum name="EGL_TEXTURE_2D"/>
            <enum name="EGL_TEXTURE_FORMAT"/>
            <enum name="EGL_TEXTURE_RGB"/>
            <enum name="EGL_TEXTURE_RGBA"/>
            <enum name="EGL_TEXTURE_TARGET"/>
            <command name="eglBindTexImage"/>
            <command name="eglReleaseTexImage"/>
            <command name="eglSurfaceAttrib"/>
            <command name="eglSwapInterval"/>
        </require>
    </feature>

    <feature api="egl" name="EGL_VERSION_1_2" number="1.2">
        <require>
            <type name="EGLenum"/>
            <type name="EGLClientBuffer"/>
        </require>
        <require>
            <enum name="EGL_ALPHA_FORMAT"/>
            <enum name="EGL_ALPHA_FORMAT_NONPRE"/>
            <enum name="EGL_ALPHA_FORMAT_PRE"/>
            <enum name="EGL_ALPHA_MASK_SIZE"/>
            <enum name="EGL_BUFFER_PRESERVED"/>
            <enum name="EGL_BUFFER_DESTROYED"/>
            <enum name="EGL_CLIENT_APIS"/>
            <enum name="EGL_COLORSPACE"/>
            <enum name="EGL_COLORSPACE_sRGB"/>
            <enum name="EGL_COLORSPACE_LINEAR"/>
            <enum name="EGL_COLOR_BUFFER_TYPE"/>
            <enum name="EGL_CONTEXT_CLIENT_TYPE"/>
            <enum name="EGL_DISPLAY_SCALING"/>
            <enum name="EGL_HORIZONTAL_RESOLUTION"/>
            <enum name="EGL_LUMINANCE_BUFFER"/>
            <enum name="EGL_LUMINANCE_SIZE"/>
            <enum name="EGL_OPENGL_ES_BIT"/>
            <enum name="EGL_OPENVG_BIT"/>
            <enum name="EGL_OPENGL_ES_API"/>
            <enum name="EGL_OPENVG_API"/>
            <enum name="EGL_OPENVG_IMAGE"/>
            <enum name="EGL_PIXEL_ASPECT_RATIO"/>
            <enum name="EGL_RENDERABLE_TYPE"/>
            <enum name="EGL_RENDER_BUFFER"/>
            <enum name="EGL_RGB_BUFFER"/>
            <enum name="EGL_SINGLE_BUFFER"/>
            <enum name="EGL_SWAP_BEHAVIOR"/>
            <enum name="EGL_UNKNOWN"/>
            <enum name="EGL_VERTICAL_RESOLUTION"/>
            <command name="eglBindAPI"/>
            <command name="eglQueryAPI"/>
            <command name="eglCreatePbufferFromClientBuffer"/>
            <command name="eglReleaseThread"/>
            <command name="eglWaitClient"/>
        </require>
    </feature>

    <feature api="egl" name="EGL_VERSION_1_3" number="1.3">
        <require>
            <enum name="EGL_CONFORMANT"/>
            <enum name="EGL_CONTEXT_CLIENT_VERSION"/>
            <enum name="EGL_MATCH_NATIVE_PIXMAP"/>
            <enum name="EGL_OPENGL_ES2_BIT"/>
            <enum name="EGL_VG_ALPHA_FORMAT"/>
            <enum name="EGL_VG_ALPHA_FORMAT_NONPRE"/>
            <enum name="EGL_VG_ALPHA_FORMAT_PRE"/>
            <enum name="EGL_VG_ALPHA_FORMAT_PRE_BIT"/>
            <enum name="EGL_VG_COLORSPACE"/>
            <enum name="EGL_VG_COLORSPACE_sRGB"/>
            <enum name="EGL_VG_COLORSPACE_LINEAR"/>
            <enum name="EGL_VG_COLORSPACE_LINEAR_BIT"/>
        </require>
    </feature>

    <feature api="egl" name="EGL_VERSION_1_4" number="1.4">
        <require>
            <enum name="EGL_DEFAULT_DISPLAY"/>
            <enum name="EGL_MULTISAMPLE_RESOLVE_BOX_BIT"/>
            <enum name="EGL_MULTISAMPLE_RESOLVE"/>
            <enum name="EGL_MULTISAMPLE_RESOLVE_DEFAULT"/>
            <enum name="EGL_MULTISAMPLE_RESOLVE_BOX"/>
            <enum name="EGL_OPENGL_API"/>
            <enum name="EGL_OPENGL_BIT"/>
            <enum name="EGL_SWAP_BEHAVIOR_PRESERVED_BIT"/>
            <command name="eglGetCurrentContext"/>
        </require>
    </feature>

    <feature api="egl" name="EGL_VERSION_1_5" number="1.5">
        <require>
            <type name="EGLSync"/>
            <type name="EGLAttrib"/>
            <type name="EGLTime"/>
            <type name="EGLImage"/>
        </require>
        <require comment="Desktop OpenGL context creation">
            <enum name="EGL_CONTEXT_MAJOR_VERSION"/>
            <enum name="EGL_CONTEXT_MINOR_VERSION"/>
            <enum name="EGL_CONTEXT_OPENGL_PROFILE_MASK"/>
            <enum name="EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY"/>
            <enum name="EGL_NO_RESET_NOTIFICATION"/>
            <enum name="EGL_LOSE_CONTEXT_ON_RESET"/>
            <enum name="EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT"/>
            <enum name="EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT"/>
            <enum name="EGL_CONTEXT_OPENGL_DEBUG"/>
            <enum name="EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE"/>
            <enum name="EGL_CONTEXT_OPENGL_ROBUST_ACCESS"/>
            <enum name="EGL_OPENGL_ES3_BIT"/>
        </require>
        <require comment="Sync objects">
            <enum name="EGL_CL_EVENT_HANDLE"/>
            <enum name="EGL_SYNC_CL_EVENT"/>
            <enum name="EGL_SYNC_CL_EVENT_COMPLETE"/>
            <enum name="EGL_SYNC_PRIOR_COMMANDS_COMPLETE"/>
            <enum name="EGL_SYNC_TYPE"/>
            <enum name="EGL_SYNC_STATUS"/>
            <enum name="EGL_SYNC_CONDITION"/>
            <enum name="EGL_SIGNALED"/>
            <enum name="EGL_UNSIGNALED"/>
            <enum name="EGL_SYNC_FLUSH_COMMANDS_BIT"/>
            <enum name="EGL_FOREVER"/>
            <enum name="EGL_TIMEOUT_EXPIRED"/>
            <enum name="EGL_CONDITION_SATISFIED"/>
            <enum name="EGL_NO_SYNC"/>
            <enum name="EGL_SYNC_FENCE"/>
            <command name="eglCreateSync"/>
            <command name="eglDestroySync"/>
            <command name="eglClientWaitSync"/>
            <command name="eglGetSyncAttrib"/>
            <command name="eglWaitSync"/>
        </require>
        <require comment="Colorspace and images">
            <enum name="EGL_GL_COLORSPACE"/>
            <enum name="EGL_GL_COLORSPACE_SRGB"/>
            <enum name="EGL_GL_COLORSPACE_LINEAR"/>
            <enum name="EGL_GL_RENDERBUFFER"/>
            <enum name="EGL_GL_TEXTURE_2D"/>
            <enum name="EGL_GL_TEXTURE_LEVEL"/>
            <enum name="EGL_GL_TEXTURE_3D"/>
            <enum name="EGL_GL_TEXTURE_ZOFFSET"/>
            <enum name="EGL_GL_TEXTURE_CUBE_MAP_POSITIVE_X"/>
            <enum name="EGL_GL_TEXTURE_CUBE_MAP_NEGATIVE_X"/>
            <enum name="EGL_GL_TEXTURE_CUBE_MAP_POSITIVE_Y"/>
            <enum name="EGL_GL_TEXTURE_CUBE_MAP_NEGATIVE_Y"/>
            <enum name="EGL_GL_TEXTURE_CUBE_MAP_POSITIVE_Z"/>
            <enum name="EGL_GL_TEXTURE_CUBE_MAP_NEGATIVE_Z"/>
            <enum name="EGL_IMAGE_PRESERVED"/>
            <enum name="EGL_NO_IMAGE"/>
            <command name="eglCreateImage"/>
            <command name="eglDestroyImage"/>
        </require>
        <require comment="Platform displays">
            <command name="eglGetPlatformDisplay"/>
            <command name="eglCreatePlatformWindowSurface"/>
            <command name="eglCreatePlatformPixmapSurface"/>
        </require>
    </feature>

    <!-- SECTION: extensions -->
    <extensions>
        <extension name="EGL_EXT_device_base" supported="egl" comment="Union of EGL_EXT_device_enumeration and EGL_EXT_device_query">
            <require>
                <type name="EGLDeviceEXT"/>
                <type name="EGLAttrib"/>
                <enum name="EGL_NO_DEVICE_EXT"/>
                <enum name="EGL_BAD_DEVICE_EXT"/>
                <enum name="EGL_DEVICE_EXT"/>
                <command name="eglQueryDeviceAttribEXT"/>
                <command name="eglQueryDeviceStringEXT"/>
                <command name="eglQueryDevicesEXT"/>
                <command name="eglQueryDisplayAttribEXT"/>
            </require>
        </extension>
        <extension name="EGL_EXT_device_drm" supported="egl">
            <require>
                <enum name="EGL_DRM_DEVICE_FILE_EXT"/>
                <enum name="EGL_DRM_MASTER_FD_EXT"/>
            </require>
        </extension>
        <extension name="EGL_EXT_device_enumeration" supported="egl">
            <require>
                <type name="EGLDeviceEXT"/>
                <command name="eglQueryDevicesEXT"/>
            </require>
        </extension>
        <extension name="EGL_EXT_device_query" supported="egl">
            <require>
                <type name="EGLDeviceEXT"/>
                <type name="EGLAttrib"/>
                <enum name="EGL_NO_DEVICE_EXT"/>
                <enum name="EGL_BAD_DEVICE_EXT"/>
                <enum name="EGL_DEVICE_EXT"/>
                <command name="eglQueryDeviceAttribEXT"/>
                <command name="eglQueryDeviceStringEXT"/>
                <command name="eglQueryDisplayAttribEXT"/>
            </require>
        </extension>
        <extension name="EGL_EXT_platform_base" supported="egl">
            <require>
                <command name="eglGetPlatformDisplayEXT"/>
                <command name="eglCreatePlatformWindowSurfaceEXT"/>
                <command name="eglCreatePlatformPixmapSurfaceEXT"/>
            </require>
        </extension>
        <extension name="EGL_EXT_platform_device" supported="egl">
            <require>
                <enum name="EGL_PLATFORM_DEVICE_EXT"/>
            </require>
        </extension>
        <extension name="EGL_EXT_platform_x11" supported="egl">
            <require>
                <enum name="EGL_PLATFORM_X11_EXT"/>
                <enum name="EGL_PLATFORM_X11_SCREEN_EXT"/>
            </require>
        </extension>
        <extension name="EGL_KHR_client_get_all_proc_addresses" supported="egl">
            <!-- Client extension (advertised with EGL_NO_DISPLAY). Behaviour only: eglGetProcAddress also returns core entry points; no new commands or tokens -->
        </extension>
        <extension name="EGL_KHR_create_context" supported="egl">
            <require>
                <enum name="EGL_CONTEXT_MAJOR_VERSION_KHR"/>
                <enum name="EGL_CONTEXT_MINOR_VERSION_KHR"/>
                <enum name="EGL_CONTEXT_FLAGS_KHR"/>
                <enum name="EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR"/>
                <enum name="EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY_KHR"/>
                <enum name="EGL_NO_RESET_NOTIFICATION_KHR"/>
                <enum name="EGL_LOSE_CONTEXT_ON_RESET_KHR"/>
                <enum name="EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR"/>
                <enum name="EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR"/>
                <enum name="EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR"/>
                <enum name="EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR"/>
                <enum name="EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT_KHR"/>
                <enum name="EGL_OPENGL_ES3_BIT_KHR"/>
            </require>
        </extension>
        <extension name="EGL_KHR_get_all_proc_addresses" supported="egl">
            <!-- Behaviour only: eglGetProcAddress also returns core entry points; no new commands or tokens -->
        </extension>
        <extension name="EGL_KHR_no_config_context" supported="egl">
            <require>
                <enum name="EGL_NO_CONFIG_KHR"/>
            </require>
        </extension>
        <extension name="EGL_KHR_platform_x11" supported="egl">
            <require>
                <enum name="EGL_PLATFORM_X11_KHR"/>
                <enum name="EGL_PLATFORM_X11_SCREEN_KHR"/>
            </require>
        </extension>
        <extension name="EGL_KHR_surfaceless_context" supported="egl">
            <!-- Behaviour only: eglMakeCurrent accepts EGL_NO_SURFACE; no new commands or tokens -->
        </extension>
        <extension name="EGL_MESA_platform_surfaceless" supported="egl">
            <require>
                <enum name="EGL_PLATFORM_SURFACELESS_MESA"/>
            </require>
        </extension>
    </extensions>
</registry>
