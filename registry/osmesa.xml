<?xml version="1.0" encoding="UTF-8"?>
<registry>
    <comment>
Supplement registry for OSMesa, the Mesa off-screen rendering interface, in
the same XML schema as the Khronos gl.xml and glx.xml. There is no Khronos
registry for this interface; this file describes the OSMesa interface as
published by Mesa in GL/osmesa.h (interface version 11.2) and is maintained
with the project.

The GL types used in the signatures (GLenum, GLint, GLsizei, GLboolean) are
not defined here: this file is always read together with gl.xml, which
defines them. Groups named here that hold GL tokens (Boolean, PixelType) are
the gl.xml groups of the same name.
    </comment>

    <!-- SECTION: types. Only the OSMesa types; GL types come from gl.xml. -->
    <types>
        <type>typedef struct osmesa_context *<name>OSMesaContext</name>;</type>
        <type>typedef void (*<name>OSMESAproc</name>)();</type>
    </types>

    <!-- SECTION: enumerants -->

    <enums namespace="OSMesa" group="OSMesaVersion" comment="Version of the interface described by the header">
        <enum value="11"            name="OSMESA_MAJOR_VERSION"                     group="OSMesaVersion"/>
        <enum value="2"             name="OSMESA_MINOR_VERSION"                     group="OSMesaVersion"/>
        <enum value="0"             name="OSMESA_PATCH_VERSION"                     group="OSMesaVersion"/>
    </enums>

    <enums namespace="OSMesa" group="OSMesaFormat" comment="Color buffer formats; three of them are the GL tokens of the same meaning">
        <enum value="0x1900"        name="OSMESA_COLOR_INDEX"                       group="OSMesaFormat" comment="GL_COLOR_INDEX"/>
        <enum value="0x1908"        name="OSMESA_RGBA"                              group="OSMesaFormat" comment="GL_RGBA"/>
        <enum value="0x1"           name="OSMESA_BGRA"                              group="OSMesaFormat"/>
        <enum value="0x2"           name="OSMESA_ARGB"                              group="OSMesaFormat"/>
        <enum value="0x1907"        name="OSMESA_RGB"                               group="OSMesaFormat" comment="GL_RGB"/>
        <enum value="0x4"           name="OSMESA_BGR"                               group="OSMesaFormat"/>
        <enum value="0x5"           name="OSMESA_RGB_565"                           group="OSMesaFormat"/>
    </enums>

    <enums namespace="OSMesa" group="OSMesaPixelStoreParameter" comment="OSMesaPixelStore parameters (also readable with OSMesaGetIntegerv)">
        <enum value="0x10"          name="OSMESA_ROW_LENGTH"                        group="OSMesaPixelStoreParameter,OSMesaGetIntegervParameter"/>
        <enum value="0x11"          name="OSMESA_Y_UP"                              group="OSMesaPixelStoreParameter,OSMesaGetIntegervParameter"/>
    </enums>

    <enums namespace="OSMesa" group="OSMesaGetIntegervParameter" comment="OSMesaGetIntegerv parameters">
        <enum value="0x20"          name="OSMESA_WIDTH"                             group="OSMesaGetIntegervParameter"/>
        <enum value="0x21"          name="OSMESA_HEIGHT"                            group="OSMesaGetIntegervParameter"/>
        <enum value="0x22"          name="OSMESA_FORMAT"                            group="OSMesaGetIntegervParameter,OSMesaContextAttribute"/>
        <enum value="0x23"          name="OSMESA_TYPE"                              group="OSMesaGetIntegervParameter"/>
        <enum value="0x24"          name="OSMESA_MAX_WIDTH"                         group="OSMesaGetIntegervParameter"/>
        <enum value="0x25"          name="OSMESA_MAX_HEIGHT"                        group="OSMesaGetIntegervParameter"/>
    </enums>

    <enums namespace="OSMesa" group="OSMesaContextAttribute" comment="OSMesaCreateContextAttribs attribute names (the list is terminated by 0) and profile values">
        <enum value="0x30"          name="OSMESA_DEPTH_BITS"                        group="OSMesaContextAttribute"/>
        <enum value="0x31"          name="OSMESA_STENCIL_BITS"                      group="OSMesaContextAttribute"/>
        <enum value="0x32"          name="OSMESA_ACCUM_BITS"                        group="OSMesaContextAttribute"/>
        <enum value="0x33"          name="OSMESA_PROFILE"                           group="OSMesaContextAttribute"/>
        <enum value="0x34"          name="OSMESA_CORE_PROFILE"                      group="OSMesaProfile"/>
        <enum value="0x35"          name="OSMESA_COMPAT_PROFILE"                    group="OSMesaProfile"/>
        <enum value="0x36"          name="OSMESA_CONTEXT_MAJOR_VERSION"             group="OSMesaContextAttribute"/>
        <enum value="0x37"          name="OSMESA_CONTEXT_MINOR_VERSION"             group="OSMesaContextAttribute"/>
    </enums>

    <!-- SECTION: commands -->
    <commands namespace="OSMesa">
        <command>
            <proto>void <name>OSMesaColorClamp</name></proto>
            <param group="Boolean"><ptype>GLboolean</ptype> <name>enable</name></param>
        </command>
        <command>
            <proto><ptype>OSMesaContext</ptype> <name>OSMesaCreateContext</name></proto>
            <param group="OSMesaFormat"><ptype>GLenum</ptype> <name>format</name></param>
            <param><ptype>OSMesaContext</ptype> <name>sharelist</name></param>
        </command>
        <command>
            <proto><ptype>OSMesaContext</ptype> <name>OSMesaCreateContextAttribs</name></proto>
            <param group="OSMesaContextAttribute" len="attribList">const int *<name>attribList</name></param>
            <param><ptype>OSMesaContext</ptype> <name>sharelist</name></param>
        </command>
        <command>
            <proto><ptype>OSMesaContext</ptype> <name>OSMesaCreateContextExt</name></proto>
            <param group="OSMesaFormat"><ptype>GLenum</ptype> <name>format</name></param>
            <param><ptype>GLint</ptype> <name>depthBits</name></param>
            <param><ptype>GLint</ptype> <name>stencilBits</name></param>
            <param><ptype>GLint</ptype> <name>accumBits</name></param>
            <param><ptype>OSMesaContext</ptype> <name>sharelist</name></param>
        </command>
        <command>
            <proto>void <name>OSMesaDestroyContext</name></proto>
            <param><ptype>OSMesaContext</ptype> <name>ctx</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>GLboolean</ptype> <name>OSMesaGetColorBuffer</name></proto>
            <param><ptype>OSMesaContext</ptype> <name>c</name></param>
            <param len="1"><ptype>GLint</ptype> *<name>width</name></param>
            <param len="1"><ptype>GLint</ptype> *<name>height</name></param>
            <param group="OSMesaFormat" len="1"><ptype>GLint</ptype> *<name>format</name></param>
            <param len="1">void **<name>buffer</name></param>
        </command>
        <command>
            <proto><ptype>OSMesaContext</ptype> <name>OSMesaGetCurrentContext</name></proto>
        </command>
        <command>
            <proto group="Boolean"><ptype>GLboolean</ptype> <name>OSMesaGetDepthBuffer</name></proto>
            <param><ptype>OSMesaContext</ptype> <name>c</name></param>
            <param len="1"><ptype>GLint</ptype> *<name>width</name></param>
            <param len="1"><ptype>GLint</ptype> *<name>height</name></param>
            <param len="1"><ptype>GLint</ptype> *<name>bytesPerValue</name></param>
            <param len="1">void **<name>buffer</name></param>
        </command>
        <command>
            <proto>void <name>OSMesaGetIntegerv</name></proto>
            <param group="OSMesaGetIntegervParameter"><ptype>GLint</ptype> <name>pname</name></param>
            <param len="1"><ptype>GLint</ptype> *<name>value</name></param>
        </command>
        <command>
            <proto><ptype>OSMESAproc</ptype> <name>OSMesaGetProcAddress</name></proto>
            <param>const char *<name>funcName</name></param>
        </command>
        <command>
            <proto group="Boolean"><ptype>GLboolean</ptype> <name>OSMesaMakeCurrent</name></proto>
            <param><ptype>OSMesaContext</ptype> <name>ctx</name></param>
            <param len="COMPSIZE(type,width,height)">void *<name>buffer</name></param>
            <param group="PixelType"><ptype>GLenum</ptype> <name>type</name></param>
            <param><ptype>GLsizei</ptype> <name>width</name></param>
            <param><ptype>GLsizei</ptype> <name>height</name></param>
        </command>
        <command>
            <proto>void <name>OSMesaPixelStore</name></proto>
            <param group="OSMesaPixelStoreParameter"><ptype>GLint</ptype> <name>pname</name></param>
            <param><ptype>GLint</ptype> <name>value</name></param>
        </command>
        <command>
            <proto>void <name>OSMesaPostprocess</name></proto>
            <param><ptype>OSMesaContext</ptype> <name>osmesa</name></param>
            <param>const char *<name>filter</name></param>
            <param>unsigned <name>enable_value</name></param>
        </command>
    </commands>

    <!-- SECTION: the whole interface as one feature -->
    <feature api="osmesa" name="OSMESA_VERSION_11_2" number="11.2">
        <require comment="Types">
            <type name="OSMesaContext"/>
            <type name="OSMESAproc"/>
        </require>
        <require comment="Enumerants">
            <enum name="OSMESA_MAJOR_VERSION"/>
            <enum name="OSMESA_MINOR_VERSION"/>
            <enum name="OSMESA_PATCH_VERSION"/>
            <enum name="OSMESA_COLOR_INDEX"/>
            <enum name="OSMESA_RGBA"/>
            <enum name="OSMESA_BGRA"/>
            <enum name="OSMESA_ARGB"/>
            <enum name="OSMESA_RGB"/>
            <enum name="OSMESA_BGR"/>
            <enum name="OSMESA_RGB_565"/>
            <enum name="OSMESA_ROW_LENGTH"/>
            <enum name="OSMESA_Y_UP"/>
            <enum name="OSMESA_WIDTH"/>
            <enum name="OSMESA_HEIGHT"/>
            <enum name="OSMESA_FORMAT"/>
            <enum name="OSMESA_TYPE"/>
            <enum name="OSMESA_MAX_WIDTH"/>
            <enum name="OSMESA_MAX_HEIGHT"/>
            <enum name="OSMESA_DEPTH_BITS"/>
            <enum name="OSMESA_STENCIL_BITS"/>
            <enum name="OSMESA_ACCUM_BITS"/>
            <enum name="OSMESA_PROFILE"/>
            <enum name="OSMESA_CORE_PROFILE"/>
            <enum name="OSMESA_COMPAT_PROFILE"/>
            <enum name="OSMESA_CONTEXT_MAJOR_VERSION"/>
            <enum name="OSMESA_CONTEXT_MINOR_VERSION"/>
        </require>
        <require comment="Commands">
            <command name="OSMesaCreateContext"/>
            <command name="OSMesaCreateContextExt"/>
            <command name="OSMesaCreateContextAttribs"/>
            <command name="OSMesaDestroyContext"/>
            <command name="OSMesaMakeCurrent"/>
            <command name="OSMesaGetCurrentContext"/>
            <command name="OSMesaPixelStore"/>
            <command name="OSMesaGetIntegerv"/>
            <command name="OSMesaGetDepthBuffer"/>
            <command name="OSMesaGetColorBuffer"/>
            <command name="OSMesaGetProcAddress"/>
            <command name="OSMesaColorClamp"/>
            <command name="OSMesaPostprocess"/>
        </require>
    </feature>
</registry>
