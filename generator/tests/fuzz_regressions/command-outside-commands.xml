<?xml version="1.0" encoding="UTF-8"?>
<registry>
<types>
            <!-- These are dependencies GL types require to be declared legally -->
        <type name="khrplatform">#include &lt;KHR/khrplatform.h&gt;</type>
            <!-- These are actual GL types -->
        <type>typedef unsigned int <name>GLenum</name>;</type>
        <type>typedef unsigned char <name>GLboolean</name>;</type>
        <type>typedef unsigned int <name>GLbitfield</name>;</type>
        <type comment="Not an actual GL type, though used in headers in the past">typedef void <name>GLvoid</name>;</type>
        <type requires="khrplatform">typedef khronos_int8_t <name>GLbyte</name>;</type>
        <type requires="khrplatform">typedef khronos_uint8_t <name>GLubyte</name>;</type>
        <type requires="khrplatform">typedef khronos_int16_t <name>GLshort</name>;</type>
        <type requires="khrplatform">typedef khronos_uint16_t <name>GLushort</name>;</type>
        <type>typedef int <name>GLint</name>;</type>
        <type>typedef unsigned int <name>GLuint</name>;</type>
        <type requires="khrplatform">typedef khronos_int32_t <name>GLclampx</name>;</type>
        <type>typedef int <name>GLsizei</name>;</type>
        <type requires="khrplatform">typedef khronos_float_t <name>GLfloat</name>;</type>
        <type requires="khrplatform">typedef khronos_float_t <name>GLclampf</name>;</type>
        <type>typedef double <name>GLdouble</name>;</type>
        <type>typedef double <name>GLclampd</name>;</type>
        <type>typedef void *<name>GLeglClientBufferEXT</name>;</type>
        <type>typedef void *<name>GLeglImageOES</name>;</type>
        <type>typedef char <name>GLchar</name>;</type>
        <type>typedef char <name>GLcharARB</name>;</type>
        <type name="GLhandleARB">#ifdef __APPLE__
typedef void *GLhandleARB;
#else
typedef unsigned int GLhandleARB;
#endif</type>
        <type requires="khrplatform">typedef khronos_uint16_t <name>GLhalf</name>;</type>
        <type requires="khrplatform">typedef khronos_uint16_t <name>GLhalfARB</name>;</type>
        <type requires="khrplatform">typedef khronos_int32_t <name>GLfixed</name>;</type>
        <type requires="khrplatform">typedef khronos_intptr_t <name>GLintptr</name>;</type>
        <type requires="khrplatform">typedef khronos_intptr_t <name>GLintptrARB</name>;</type>
        <type requires="khrplatform">typedef khronos_ssize_t <name>GLsizeiptr</name>;</type>
        <type requires="khrplatform">typedef khronos_ssize_t <name>GLsizeiptrARB</name>;</type>
        <type requires="khrplatform">typedef khronos_int64_t <name>GLint64</name>;</type>
        <type requires="khrplatform">typedef khronos_int64_t <name>GLint64EXT</name>;</type>
        <type requires="khrplatform">typedef khronos_uint64_t <name>GLuint64</name>;</type>
        <type requires="khrplatform">typedef khronos_uint64_t <name>GLuint64EXT</name>;</type>
        <type>typedef struct __GLsync *<name>GLsync</name>;</type>
        <type comment="compatible with OpenCL cl_context"><name>struct _cl_context</name>;</type>
        <type comment="compatible with OpenCL cl_event"><name>struct _cl_event</name>;</type>
        <type>typedef void (<apientry/> *<name>GLDEBUGPROC</name>)(GLenum source,GLenum type,GLuint id,GLenum severity,GLsizei length,const GLchar *message,const void *userParam);</type>
        <type>typedef void (<apientry/> *<name>GLDEBUGPROCARB</name>)(GLenum source,GLenum type,GLuint id,GLenum severity,GLsizei length,const GLchar *message,const void *userParam);</type>
        <type>typedef void (<apientry/> *<name>GLDEBUGPROCKHR</name>)(GLenum source,GLenum type,GLuint id,GLenum severity,GLsizei length,const GLchar *message,const void *userParam);</type>

            <!-- Vendor extension types -->
        <type>typedef void (<apientry/> *<name>GLDEBUGPROCAMD</name>)(GLuint id,GLenum category,GLenum severity,GLsizei length,const GLchar *message,void *userParam);</type>
        <type>typedef unsigned short <name>GLhalfNV</name>;</type>
        <type requires="GLintptr">typedef GLintptr <name>GLvdpauSurfaceNV</name>;</type>
        <type>typedef void (<apientry/> *<name>GLVULKANPROCNV</name>)(void);</type>
    </types>
<enums namespace="GL" group="AttribMask" type="bitmask">
        <enum value="0x00000001" name="GL_CURRENT_BIT" group="AttribMask"/>
        <enum value="0x00000002" name="GL_POINT_BIT" group="AttribMask"/>
        <enum value="0x00000004" name="GL_LINE_BIT" group="AttribMask"/>
        <enum value="0x00000008" name="GL_POLYGON_BIT" group="AttribMask"/>
        <enum value="0x00000010" name="GL_POLYGON_STIPPLE_BIT" group="AttribMask"/>
        <enum value="0x00000020" name="GL_PIXEL_MODE_BIT" group="AttribMask"/>
        <enum value="0x00000040" name="GL_LIGHTING_BIT" group="AttribMask"/>
        <enum value="0x00000080" name="GL_FOG_BIT" group="AttribMask"/>
        <enum value="0x00000100" name="GL_DEPTH_BUFFER_BIT" group="ClearBufferMask,AttribMask"/>
        <enum value="0x00000200" name="GL_ACCUM_BUFFER_BIT" group="ClearBufferMask,AttribMask"/>
        <enum value="0x00000400" name="GL_STENCIL_BUFFER_BIT" group="ClearBufferMask,AttribMask"/>
        <enum value="0x00000800" name="GL_VIEWPORT_BIT" group="AttribMask"/>
        <enum value="0x00001000" name="GL_TRANSFORM_BIT" group="AttribMask"/>
        <enum value="0x00002000" name="GL_ENABLE_BIT" group="AttribMask"/>
        <enum value="0x00004000" name="GL_COLOR_BUFFER_BIT" group="ClearBufferMask,AttribMask"/>
        <enum value="0x00008000" name="GL_HINT_BIT" group="AttribMask"/>
        <enum value="0x00010000" name="GL_EVAL_BIT" group="AttribMask"/>
        <enum value="0x00020000" name="GL_LIST_BIT" group="AttribMask"/>
        <enum value="0x00040000" name="GL_TEXTURE_BIT" group="AttribMask"/>
        <enum value="0x00080000" name="GL_SCISSOR_BIT" group="AttribMask"/>
        <enum value="0x20000000" name="GL_MULTISAMPLE_BIT" group="AttribMask"/>
        <enum value="0x20000000" name="GL_MULTISAMPLE_BIT_ARB" group="AttribMask"/>
        <enum value="0x20000000" name="GL_MULTISAMPLE_BIT_EXT" group="AttribMask"/>
        <enum value="0x20000000" name="GL_MULTISAMPLE_BIT_3DFX" group="AttribMask"/>
        <enum value="0xFFFFFFFF" name="GL_ALL_ATTRIB_BITS" comment="Guaranteed to mark all attribute groups at once" group="AttribMask"/>
    </enums>
<command>
            <proto>void <name>glActiveTexture</name></proto>
            <param group="TextureUnit"><ptype>GLenum</ptype> <name>texture</name></param>
            <glx type="render" opcode="197"/>
        </command>
<command>
            <proto>void <name>glAccumxOES</name></proto>
            <param><ptype>GLenum</ptype> <name>op</name></param>
            <param><ptype>GLfixed</ptype> <name>value</name></param>
        </command>
<command>
            <proto>void <name>glActiveProgramEXT</name></proto>
            <param class="program"><ptype>GLuint</ptype> <name>program</name></param>
        </command>
<command>
            <proto>void <name>glActiveShaderProgram</name></proto>
            <param class="program pipeline"><ptype>GLuint</ptype> <name>pipeline</name></param>
            <param class="program"><ptype>GLuint</ptype> <name>program</name></param>
        </command>
<command>
            <proto>void <name>glActiveShaderProgramEXT</name></proto>
            <param class="program pipeline"><ptype>GLuint</ptype> <name>pipeline</name></param>
            <param class="program"><ptype>GLuint</ptype> <name>program</name></param>
        </command>
<command>
            <proto>void <name>glActiveStencilFaceEXT</name></proto>
            <param group="StencilFaceDirection"><ptype>GLenum</ptype> <name>face</name></param>
            <glx type="render" opcode="4220"/>
        </command>
<commands namespace="GL">
<command>
            <proto>void <name>glAccum</name></proto>
            <param group="AccumOp"><ptype>GLenum</ptype> <name>op</name></param>
            <param group="CoordF"><ptype>GLfloat</ptype> <name>value</name></param>
            <glx type="render" opcode="137"/>
        </command>
<command>
            <proto>void <name>glActiveTextureARB</name></proto>
            <param group="TextureUnit"><ptype>GLenum</ptype> <name>texture</name></param>
            <alias name="glActiveTexture"/>
            <glx type="render" opcode="197"/>
        </command>
<command>
            <proto>void <name>glActiveVaryingNV</name></proto>
            <param class="program"><ptype>GLuint</ptype> <name>program</name></param>
            <param len="COMPSIZE(name)">const <ptype>GLchar</ptype> *<name>name</name></param>
        </command>
<command>
            <proto>void <name>glAlphaFragmentOp1ATI</name></proto>
            <param group="FragmentOpATI"><ptype>GLenum</ptype> <name>op</name></param>
            <param><ptype>GLuint</ptype> <name>dst</name></param>
            <param><ptype>GLuint</ptype> <name>dstMod</name></param>
            <param><ptype>GLuint</ptype> <name>arg1</name></param>
            <param><ptype>GLuint</ptype> <name>arg1Rep</name></param>
            <param><ptype>GLuint</ptype> <name>arg1Mod</name></param>
        </command>
<command>
            <proto>void <name>glAlphaFragmentOp2ATI</name></proto>
            <param group="FragmentOpATI"><ptype>GLenum</ptype> <name>op</name></param>
            <param><ptype>GLuint</ptype> <name>dst</name></param>
            <param><ptype>GLuint</ptype> <name>dstMod</name></param>
            <param><ptype>GLuint</ptype> <name>arg1</name></param>
            <param><ptype>GLuint</ptype> <name>arg1Rep</name></param>
            <param><ptype>GLuint</ptype> <name>arg1Mod</name></param>
            <param><ptype>GLuint</ptype> <name>arg2</name></param>
            <param><ptype>GLuint</ptype> <name>arg2Rep</name></param>
            <param><ptype>GLuint</ptype> <name>arg2Mod</name></param>
        </command>
<command>
            <proto>void <name>glAlphaFragmentOp3ATI</name></proto>
            <param group="FragmentOpATI"><ptype>GLenum</ptype> <name>op</name></param>
            <param><ptype>GLuint</ptype> <name>dst</name></param>
            <param><ptype>GLuint</ptype> <name>dstMod</name></param>
            <param><ptype>GLuint</ptype> <name>arg1</name></param>
            <param><ptype>GLuint</ptype> <name>arg1Rep</name></param>
            <param><ptype>GLuint</ptype> <name>arg1Mod</name></param>
            <param><ptype>GLuint</ptype> <name>arg2</name></param>
            <param><ptype>GLuint</ptype> <name>arg2Rep</name></param>
            <param><ptype>GLuint</ptype> <name>arg2Mod</name></param>
            <param><ptype>GLuint</ptype> <name>arg3</name></param>
            <param><ptype>GLuint</ptype> <name>arg3Rep</name></param>
            <param><ptype>GLuint</ptype> <name>arg3Mod</name></param>
        </command>
<command>
            <proto>void <name>glAlphaFunc</name></proto>
            <param group="AlphaFunction"><ptype>GLenum</ptype> <name>func</name></param>
            <param><ptype>GLfloat</ptype> <name>ref</name></param>
            <glx type="render" opcode="159"/>
        </command>
<command>
            <proto>void <name>glAlphaFuncQCOM</name></proto>
            <param><ptype>GLenum</ptype> <name>func</name></param>
            <param><ptype>GLclampf</ptype> <name>ref</name></param>
        </command>
<command>
            <proto>void <name>glAlphaFuncx</name></proto>
            <param group="AlphaFunction"><ptype>GLenum</ptype> <name>func</name></param>
            <param><ptype>GLfixed</ptype> <name>ref</name></param>
        </command>
<command>
            <proto>void <name>glAlphaFuncxOES</name></proto>
            <param group="AlphaFunction"><ptype>GLenum</ptype> <name>func</name></param>
            <param group="ClampedFixed"><ptype>GLfixed</ptype> <name>ref</name></param>
        </command>
<command>
            <proto>void <name>glAlphaToCoverageDitherControlNV</name></proto>
            <param><ptype>GLenum</ptype> <name>mode</name></param>
        </command>
<command>
            <proto>void <name>glApplyFramebufferAttachmentCMAAINTEL</name></proto>
        </command>
<command>
            <proto>void <name>glApplyTextureEXT</name></proto>
            <param group="LightTextureModeEXT"><ptype>GLenum</ptype> <name>mode</name></param>
        </command>
<command>
            <proto group="Boolean"><ptype>GLboolean</ptype> <name>glAcquireKeyedMutexWin32EXT</name></proto>
            <param><ptype>GLuint</ptype> <name>memory</name></param>
            <param><ptype>GLuint64</ptype> <name>key</name></param>
            <param><ptype>GLuint</ptype> <name>timeout</name></param>
        </command>
<command>
            <proto group="Boolean"><ptype>GLboolean</ptype> <name>glAreProgramsResidentNV</name></proto>
            <param><ptype>GLsizei</ptype> <name>n</name></param>
            <param class="program" len="n">const <ptype>GLuint</ptype> *<name>programs</name></param>
            <param group="Boolean" len="n"><ptype>GLboolean</ptype> *<name>residences</name></param>
            <glx type="vendor" opcode="1293"/>
        </command>
<command>
            <proto group="Boolean"><ptype>GLboolean</ptype> <name>glAreTexturesResident</name></proto>
            <param><ptype>GLsizei</ptype> <name>n</name></param>
            <param class="texture" group="Texture" len="n">const <ptype>GLuint</ptype> *<name>textures</name></param>
            <param group="Boolean" len="n"><ptype>GLboolean</ptype> *<name>residences</name></param>
            <glx type="single" opcode="143"/>
        </command>
<command>
            <proto group="Boolean"><ptype>GLboolean</ptype> <name>glAreTexturesResidentEXT</name></proto>
            <param><ptype>GLsizei</ptype> <name>n</name></param>
            <param class="texture" group="Texture" len="n">const <ptype>GLuint</ptype> *<name>textures</name></param>
            <param group="Boolean" len="n"><ptype>GLboolean</ptype> *<name>residences</name></param>
            <glx type="vendor" opcode="11"/>
        </command>
<command>
            <proto>void <name>glArrayElement</name></proto>
            <param><ptype>GLint</ptype> <name>i</name></param>
        </command>
<command>
            <proto>void <name>glArrayElementEXT</name></proto>
            <param><ptype>GLint</ptype> <name>i</name></param>
            <alias name="glArrayElement"/>
        </command>
<command>
            <proto>void <name>glArrayObjectATI</name></proto>
            <param group="EnableCap"><ptype>GLenum</ptype> <name>array</name></param>
            <param><ptype>GLint</ptype> <name>size</name></param>
            <param group="ScalarType"><ptype>GLenum</ptype> <name>type</name></param>
            <param><ptype>GLsizei</ptype> <name>stride</name></param>
            <param class="buffer"><ptype>GLuint</ptype> <name>buffer</name></param>
            <param><ptype>GLuint</ptype> <name>offset</name></param>
        </command><command>
            <proto>void <name>glArrayObjectATI</name></proto>
            <param group="EnableCap"><ptype>GLenum</ptype> <name>array</name></param>
            <param><ptype>GLint</ptype> <name>size</name></param>
            <param group="ScalarType"><ptype>GLenum</ptype> <name>type</name></param>
            <param><ptype>GLsizei</ptype> <name>stride</name></param>
            <param class="buffer"><ptype>GLuint</ptype> <name>buffer</name></param>
            <param><ptype>GLuint</ptype> <name>offset</name></param>
        </command>
<command>
            <proto><ptype>GLuint</ptype> <name>glAsyncCopyBufferSubDataNVX</name></proto>
            <param><ptype>GLsizei</ptype> <name>waitSemaphoreCount</name></param>
            <param len="waitSemaphoreCount">const <ptype>GLuint</ptype> *<name>waitSemaphoreArray</name></param>
            <param len="waitSemaphoreCount">const <ptype>GLuint64</ptype> *<name>fenceValueArray</name></param>
            <param><ptype>GLuint</ptype> <name>readGpu</name></param>
            <param><ptype>GLbitfield</ptype> <name>writeGpuMask</name></param>
            <param class="buffer"><ptype>GLuint</ptype> <name>readBuffer</name></param>
            <param class="buffer"><ptype>GLuint</ptype> <name>writeBuffer</name></param>
            <param><ptype>GLintptr</ptype> <name>readOffset</name></param>
            <param><ptype>GLintptr</ptype> <name>writeOffset</name></param>
            <param><ptype>GLsizeiptr</ptype> <name>size</name></param>
            <param><ptype>GLsizei</ptype> <name>signalSemaphoreCount</name></param>
            <param len="signalSemaphoreCount">const <ptype>GLuint</ptype> *<name>signalSemaphoreArray</name></param>
            <param len="signalSemaphoreCount">const <ptype>GLuint64</ptype> *<name>signalValueArray</name></param>
        </command>
<command>
            <proto><ptype>GLuint</ptype> <name>glAsyncCopyImageSubDataNVX</name></proto>
            <param><ptype>GLsizei</ptype> <name>waitSemaphoreCount</name></param>
            <param len="waitSemaphoreCount">const <ptype>GLuint</ptype> *<name>waitSemaphoreArray</name></param>
            <param len="waitSemaphoreCount">const <ptype>GLuint64</ptype> *<name>waitValueArray</name></param>
            <param><ptype>GLuint</ptype> <name>srcGpu</name></param>
            <param><ptype>GLbitfield</ptype> <name>dstGpuMask</name></param>
            <param><ptype>GLuint</ptype> <name>srcName</name></param>
            <param><ptype>GLenum</ptype> <name>srcTarget</name></param>
            <param><ptype>GLint</ptype> <name>srcLevel</name></param>
            <param><ptype>GLint</ptype> <name>srcX</name></param>
            <param><ptype>GLint</ptype> <name>srcY</name></param>
            <param><ptype>GLint</ptype> <name>srcZ</name></param>
            <param><ptype>GLuint</ptype> <name>dstName</name></param>
            <param><ptype>GLenum</ptype> <name>dstTarget</name></param>
            <param><ptype>GLint</ptype> <name>dstLevel</name></param>
            <param><ptype>GLint</ptype> <name>dstX</name></param>
            <param><ptype>GLint</ptype> <name>dstY</name></param>
            <param><ptype>GLint</ptype> <name>dstZ</name></param>
            <param><ptype>GLsizei</ptype> <name>srcWidth</name></param>
            <param><ptype>GLsizei</ptype> <name>srcHeight</name></param>
            <param><ptype>GLsizei</ptype> <name>srcDepth</name></param>
            <param><ptype>GLsizei</ptype> <name>signalSemaphoreCount</name></param>
            <param len="signalSemaphoreCount">const <ptype>GLuint</ptype> *<name>signalSemaphoreArray</name></param>
            <param len="signalSemaphoreCount">const <ptype>GLuint64</ptype> *<name>signalValueArray</name></param>
        </command>
<command>
            <proto>void <name>glAsyncMarkerSGIX</name></proto>
            <param><ptype>GLuint</ptype> <name>marker</name></param>
        </command>
<command>
            <proto>void <name>glAttachObjectARB</name></proto>
            <param group="handleARB"><ptype>GLhandleARB</ptype> <name>containerObj</name></param>
            <param group="handleARB"><ptype>GLhandleARB</ptype> <name>obj</name></param>
            <alias name="glAttachShader"/>
        </command>
<command>
            <proto>void <name>glAttachShader</name></proto>
            <param class="program"><ptype>GLuint</ptype> <name>program</name></param>
            <param class="shader"><ptype>GLuint</ptype> <name>shader</name></param>
        </command>
<command>
            <proto>void <name>glBegin</name></proto>
            <param group="PrimitiveType"><ptype>GLenum</ptype> <name>mode</name></param>
            <glx type="render" opcode="4"/>
        </command>
<command>
            <proto>void <name>glBeginConditionalRender</name></proto>
            <param><ptype>GLuint</ptype> <name>id</name></param>
            <param group="ConditionalRenderMode"><ptype>GLenum</ptype> <name>mode</name></param>
        </command>
<command>
            <proto>void <name>glBeginConditionalRenderNV</name></proto>
            <param><ptype>GLuint</ptype> <name>id</name></param>
            <param group="ConditionalRenderMode"><ptype>GLenum</ptype> <name>mode</name></param>
            <alias name="glBeginConditionalRender"/>
            <glx type="render" opcode="348"/>
        </command>
<command>
            <proto>void <name>glBeginConditionalRenderNVX</name></proto>
            <param><ptype>GLuint</ptype> <name>id</name></param>
        </command>
<command>
            <proto>void <name>glBeginFragmentShaderATI</name></proto>
        </command>
<command>
            <proto>void <name>glBeginOcclusionQueryNV</name></proto>
            <param><ptype>GLuint</ptype> <name>id</name></param>
        </command>
<command>
            <proto>void <name>glBeginPerfMonitorAMD</name></proto>
            <param><ptype>GLuint</ptype> <name>monitor</name></param>
        </command>
<command>
            <proto>void <name>glBeginPerfQueryINTEL</name></proto>
            <param><ptype>GLuint</ptype> <name>queryHandle</name></param>
        </command>
<command>
            <proto>void <name>glBeginQuery</name></proto>
            <param group="QueryTarget"><ptype>GLenum</ptype> <name>target</name></param>
            <param class="query"><ptype>GLuint</ptype> <name>id</name></param>
            <glx type="render" opcode="231"/>
        </command>
</commands>
<feature api="gl" name="GL_VERSION_1_0" number="1.0">
        <require>
            <type name="GLvoid" comment="No longer used in headers"/>
            <enum name="GL_DEPTH_BUFFER_BIT"/>
            <enum name="GL_STENCIL_BUFFER_BIT"/>
            <enum name="GL_COLOR_BUFFER_BIT"/>
            <enum name="GL_FALSE"/>
            <enum name="GL_TRUE"/>
            <enum name="GL_POINTS"/>
            <enum name="GL_LINES"/>
            <enum name="GL_LINE_LOOP"/>
            <enum name="GL_LINE_STRIP"/>
            <enum name="GL_TRIANGLES"/>
            <enum name="GL_TRIANGLE_STRIP"/>
            <enum name="GL_TRIANGLE_FAN"/>
            <enum name="GL_QUADS"/>
            <enum name="GL_NEVER"/>
            <enum name="GL_LESS"/>
            <enum name="GL_EQUAL"/>
            <enum name="GL_LEQUAL"/>
            <enum name="GL_GREATER"/>
            <enum name="GL_NOTEQUAL"/>
            <enum name="GL_GEQUAL"/>
            <enum name="GL_ALWAYS"/>
            <enum name="GL_ZERO"/>
            <enum name="GL_ONE"/>
            <enum name="GL_SRC_COLOR"/>
            <enum name="GL_ONE_MINUS_SRC_COLOR"/>
            <enum name="GL_SRC_ALPHA"/>
            <enum name="GL_ONE_MINUS_SRC_ALPHA"/>
            <enum name="GL_DST_ALPHA"/>
            <enum name="GL_ONE_MINUS_DST_ALPHA"/>
            <enum name="GL_DST_COLOR"/>
            <enum name="GL_ONE_MINUS_DST_COLOR"/>
            <enum name="GL_SRC_ALPHA_SATURATE"/>
            <enum name="GL_NONE"/>
            <enum name="GL_FRONT_LEFT"/>
            <enum name="GL_FRONT_RIGHT"/>
            <enum name="GL_BACK_LEFT"/>
            <enum name="GL_BACK_RIGHT"/>
            <enum name="GL_FRONT"/>
            <enum name="GL_BACK"/>
            <enum name="GL_LEFT"/>
            <enum name="GL_RIGHT"/>
            <enum name="GL_FRONT_AND_BACK"/>
            <enum name="GL_NO_ERROR"/>
            <enum name="GL_INVALID_ENUM"/>
            <enum name="GL_INVALID_VALUE"/>
            <enum name="GL_INVALID_OPERATION"/>
            <enum name="GL_OUT_OF_MEMORY"/>
            <enum name="GL_CW"/>
            <enum name="GL_CCW"/>
            <enum name="GL_POINT_SIZE"/>
            <enum name="GL_POINT_SIZE_RANGE"/>
            <enum name="GL_POINT_SIZE_GRANULARITY"/>
            <enum name="GL_LINE_SMOOTH"/>
            <enum name="GL_LINE_WIDTH"/>
            <enum name="GL_LINE_WIDTH_RANGE"/>
            <enum name="GL_LINE_WIDTH_GRANULARITY"/>
            <enum name="GL_POLYGON_MODE"/>
            <enum name="GL_POLYGON_SMOOTH"/>
            <enum name="GL_CULL_FACE"/>
            <enum name="GL_CULL_FACE_MODE"/>
            <enum name="GL_FRONT_FACE"/>
            <enum name="GL_DEPTH_RANGE"/>
            <enum name="GL_DEPTH_TEST"/>
            <enum name="GL_DEPTH_WRITEMASK"/>
            <enum name="GL_DEPTH_CLEAR_VALUE"/>
            <enum name="GL_DEPTH_FUNC"/>
            <enum name="GL_STENCIL_TEST"/>
            <enum name="GL_STENCIL_CLEAR_VALUE"/>
            <enum name="GL_STENCIL_FUNC"/>
            <enum name="GL_STENCIL_VALUE_MASK"/>
            <enum name="GL_STENCIL_FAIL"/>
            <enum name="GL_STENCIL_PASS_DEPTH_FAIL"/>
            <enum name="GL_STENCIL_PASS_DEPTH_PASS"/>
            <enum name="GL_STENCIL_REF"/>
            <enum name="GL_STENCIL_WRITEMASK"/>
            <enum name="GL_VIEWPORT"/>
            <enum name="GL_DITHER"/>
            <enum name="GL_BLEND_DST"/>
            <enum name="GL_BLEND_SRC"/>
            <enum name="GL_BLEND"/>
            <enum name="GL_LOGIC_OP_MODE"/>
            <enum name="GL_DRAW_BUFFER"/>
            <enum name="GL_READ_BUFFER"/>
            <enum name="GL_SCISSOR_BOX"/>
            <enum name="GL_SCISSOR_TEST"/>
            <enum name="GL_COLOR_CLEAR_VALUE"/>
            <enum name="GL_COLOR_WRITEMASK"/>
            <enum name="GL_DOUBLEBUFFER"/>
            <enum name="GL_STEREO"/>
            <enum name="GL_LINE_SMOOTH_HINT"/>
            <enum name="GL_POLYGON_SMOOTH_HINT"/>
            <enum name="GL_UNPACK_SWAP_BYTES"/>
            <enum name="GL_UNPACK_LSB_FIRST"/>
            <enum name="GL_UNPACK_ROW_LENGTH"/>
            <enum name="GL_UNPACK_SKIP_ROWS"/>
            <enum name="GL_UNPACK_SKIP_PIXELS"/>
            <enum name="GL_UNPACK_ALIGNMENT"/>
            <enum name="GL_PACK_SWAP_BYTES"/>
            <enum name="GL_PACK_LSB_FIRST"/>
            <enum name="GL_PACK_ROW_LENGTH"/>
            <enum name="GL_PACK_SKIP_ROWS"/>
            <enum name="GL_PACK_SKIP_PIXELS"/>
            <enum name="GL_PACK_ALIGNMENT"/>
            <enum name="GL_MAX_TEXTURE_SIZE"/>
            <enum name="GL_MAX_VIEWPORT_DIMS"/>
            <enum name="GL_SUBPIXEL_BITS"/>
            <enum name="GL_TEXTURE_1D"/>
            <enum name="GL_TEXTURE_2D"/>
            <enum name="GL_TEXTURE_WIDTH"/>
            <enum name="GL_TEXTURE_HEIGHT"/>
            <enum name="GL_TEXTURE_BORDER_COLOR"/>
            <enum name="GL_DONT_CARE"/>
            <enum name="GL_FASTEST"/>
            <enum name="GL_NICEST"/>
            <enum name="GL_BYTE"/>
            <enum name="GL_UNSIGNED_BYTE"/>
            <enum name="GL_SHORT"/>
            <enum name="GL_UNSIGNED_SHORT"/>
            <enum name="GL_INT"/>
            <enum name="GL_UNSIGNED_INT"/>
            <enum name="GL_FLOAT"/>
            <enum name="GL_STACK_OVERFLOW"/>
            <enum name="GL_STACK_UNDERFLOW"/>
            <enum name="GL_CLEAR"/>
            <enum name="GL_AND"/>
            <enum name="GL_AND_REVERSE"/>
            <enum name="GL_COPY"/>
            <enum name="GL_AND_INVERTED"/>
            <enum name="GL_NOOP"/>
            <enum name="GL_XOR"/>
            <enum name="GL_OR"/>
            <enum name="GL_NOR"/>
            <enum name="GL_EQUIV"/>
            <enum name="GL_INVERT"/>
            <enum name="GL_OR_REVERSE"/>
            <enum name="GL_COPY_INVERTED"/>
            <enum name="GL_OR_INVERTED"/>
            <enum name="GL_NAND"/>
            <enum name="GL_SET"/>
            <enum name="GL_TEXTURE"/>
            <enum name="GL_COLOR"/>
            <enum name="GL_DEPTH"/>
            <enum name="GL_STENCIL"/>
            <enum name="GL_STENCIL_INDEX"/>
            <enum name="GL_DEPTH_COMPONENT"/>
            <enum name="GL_RED"/>
            <enum name="GL_GREEN"/>
            <enum name="GL_BLUE"/>
            <enum name="GL_ALPHA"/>
            <enum name="GL_RGB"/>
            <enum name="GL_RGBA"/>
            <enum name="GL_POINT"/>
            <enum name="GL_LINE"/>
            <enum name="GL_FILL"/>
            <enum name="GL_KEEP"/>
            <enum name="GL_REPLACE"/>
            <enum name="GL_INCR"/>
            <enum name="GL_DECR"/>
            <enum name="GL_VENDOR"/>
            <enum name="GL_RENDERER"/>
            <enum name="GL_VERSION"/>
            <enum name="GL_EXTENSIONS"/>
            <enum name="GL_NEAREST"/>
            <enum name="GL_LINEAR"/>
            <enum name="GL_NEAREST_MIPMAP_NEAREST"/>
            <enum name="GL_LINEAR_MIPMAP_NEAREST"/>
            <enum name="GL_NEAREST_MIPMAP_LINEAR"/>
            <enum name="GL_LINEAR_MIPMAP_LINEAR"/>
            <enum name="GL_TEXTURE_MAG_FILTER"/>
            <enum name="GL_TEXTURE_MIN_FILTER"/>
            <enum name="GL_TEXTURE_WRAP_S"/>
            <enum name="GL_TEXTURE_WRAP_T"/>
            <enum name="GL_REPEAT"/>
            <enum name="GL_CURRENT_BIT"/>
            <enum name="GL_POINT_BIT"/>
            <enum name="GL_LINE_BIT"/>
            <enum name="GL_POLYGON_BIT"/>
            <enum name="GL_POLYGON_STIPPLE_BIT"/>
            <enum name="GL_PIXEL_MODE_BIT"/>
            <enum name="GL_LIGHTING_BIT"/>
            <enum name="GL_FOG_BIT"/>
            <enum name="GL_ACCUM_BUFFER_BIT"/>
            <enum name="GL_VIEWPORT_BIT"/>
            <enum name="GL_TRANSFORM_BIT"/>
            <enum name="GL_ENABLE_BIT"/>
            <enum name="GL_HINT_BIT"/>
            <enum name="GL_EVAL_BIT"/>
            <enum name="GL_LIST_BIT"/>
            <enum name="GL_TEXTURE_BIT"/>
            <enum name="GL_SCISSOR_BIT"/>
            <enum name="GL_ALL_ATTRIB_BITS"/>
            <enum name="GL_QUAD_STRIP"/>
            <enum name="GL_POLYGON"/>
            <enum name="GL_ACCUM"/>
            <enum name="GL_LOAD"/>
            <enum name="GL_RETURN"/>
            <enum name="GL_MULT"/>
            <enum name="GL_ADD"/>
            <enum name="GL_AUX0"/>
            <enum name="GL_AUX1"/>
            <enum name="GL_AUX2"/>
            <enum name="GL_AUX3"/>
            <enum name="GL_2D"/>
            <enum name="GL_3D"/>
            <enum name="GL_3D_COLOR"/>
            <enum name="GL_3D_COLOR_TEXTURE"/>
            <enum name="GL_4D_COLOR_TEXTURE"/>
            <enum name="GL_PASS_THROUGH_TOKEN"/>
            <enum name="GL_POINT_TOKEN"/>
            <enum name="GL_LINE_TOKEN"/>
            <enum name="GL_POLYGON_TOKEN"/>
            <enum name="GL_BITMAP_TOKEN"/>
            <enum name="GL_DRAW_PIXEL_TOKEN"/>
            <enum name="GL_COPY_PIXEL_TOKEN"/>
            <enum name="GL_LINE_RESET_TOKEN"/>
            <enum name="GL_EXP"/>
            <enum name="GL_EXP2"/>
            <enum name="GL_COEFF"/>
            <enum name="GL_ORDER"/>
            <enum name="GL_DOMAIN"/>
            <enum name="GL_PIXEL_MAP_I_TO_I"/>
            <enum name="GL_PIXEL_MAP_S_TO_S"/>
            <enum name="GL_PIXEL_MAP_I_TO_R"/>
            <enum name="GL_PIXEL_MAP_I_TO_G"/>
            <enum name="GL_PIXEL_MAP_I_TO_B"/>
            <enum name="GL_PIXEL_MAP_I_TO_A"/>
            <enum name="GL_PIXEL_MAP_R_TO_R"/>
            <enum name="GL_PIXEL_MAP_G_TO_G"/>
            <enum name="GL_PIXEL_MAP_B_TO_B"/>
            <enum name="GL_PIXEL_MAP_A_TO_A"/>
            <enum name="GL_CURRENT_COLOR"/>
            <enum name="GL_CURRENT_INDEX"/>
            <enum name="GL_CURRENT_NORMAL"/>
            <enum name="GL_CURRENT_TEXTURE_COORDS"/>
            <enum name="GL_CURRENT_RASTER_COLOR"/>
            <enum name="GL_CURRENT_RASTER_INDEX"/>
            <enum name="GL_CURRENT_RASTER_TEXTURE_COORDS"/>
            <enum name="GL_CURRENT_RASTER_POSITION"/>
            <enum name="GL_CURRENT_RASTER_POSITION_VALID"/>
            <enum name="GL_CURRENT_RASTER_DISTANCE"/>
            <enum name="GL_POINT_SMOOTH"/>
            <enum name="GL_LINE_STIPPLE"/>
            <enum name="GL_LINE_STIPPLE_PATTERN"/>
            <enum name="GL_LINE_STIPPLE_REPEAT"/>
            <enum name="GL_LIST_MODE"/>
            <enum name="GL_MAX_LIST_NESTING"/>
            <enum name="GL_LIST_BASE"/>
            <enum name="GL_LIST_INDEX"/>
            <enum name="GL_POLYGON_STIPPLE"/>
            <enum name="GL_EDGE_FLAG"/>
            <enum name="GL_LIGHTING"/>
            <enum name="GL_LIGHT_MODEL_LOCAL_VIEWER"/>
            <enum name="GL_LIGHT_MODEL_TWO_SIDE"/>
            <enum name="GL_LIGHT_MODEL_AMBIENT"/>
            <enum name="GL_SHADE_MODEL"/>
            <enum name="GL_COLOR_MATERIAL_FACE"/>
            <enum name="GL_COLOR_MATERIAL_PARAMETER"/>
            <enum name="GL_COLOR_MATERIAL"/>
            <enum name="GL_FOG"/>
            <enum name="GL_FOG_INDEX"/>
            <enum name="GL_FOG_DENSITY"/>
            <enum name="GL_FOG_START"/>
            <enum name="GL_FOG_END"/>
            <enum name="GL_FOG_MODE"/>
            <enum name="GL_FOG_COLOR"/>
            <enum name="GL_ACCUM_CLEAR_VALUE"/>
            <enum name="GL_MATRIX_MODE"/>
            <enum name="GL_NORMALIZE"/>
            <enum name="GL_MODELVIEW_STACK_DEPTH"/>
            <enum name="GL_PROJECTION_STACK_DEPTH"/>
            <enum name="GL_TEXTURE_STACK_DEPTH"/>
            <enum name="GL_MODELVIEW_MATRIX"/>
            <enum name="GL_PROJECTION_MATRIX"/>
            <enum name="GL_TEXTURE_MATRIX"/>
            <enum name="GL_ATTRIB_STACK_DEPTH"/>
            <enum name="GL_ALPHA_TEST"/>
            <enum name="GL_ALPHA_TEST_FUNC"/>
            <enum name="GL_ALPHA_TEST_REF"/>
            <enum name="GL_LOGIC_OP"/>
            <enum name="GL_AUX_BUFFERS"/>
            <enum name="GL_INDEX_CLEAR_VALUE"/>
            <enum name="GL_INDEX_WRITEMASK"/>
            <enum name="GL_INDEX_MODE"/>
            <enum name="GL_RGBA_MODE"/>
            <enum name="GL_RENDER_MODE"/>
            <enum name="GL_PERSPECTIVE_CORRECTION_HINT"/>
            <enum name="GL_POINT_SMOOTH_HINT"/>
            <enum name="GL_FOG_HINT"/>
            <enum name="GL_TEXTURE_GEN_S"/>
            <enum name="GL_TEXTURE_GEN_T"/>
            <enum name="GL_TEXTURE_GEN_R"/>
            <enum name="GL_TEXTURE_GEN_Q"/>
            <enum name="GL_PIXEL_MAP_I_TO_I_SIZE"/>
            <enum name="GL_PIXEL_MAP_S_TO_S_SIZE"/>
            <enum name="GL_PIXEL_MAP_I_TO_R_SIZE"/>
            <enum name="GL_PIXEL_MAP_I_TO_G_SIZE"/>
            <enum name="GL_PIXEL_MAP_I_TO_B_SIZE"/>
            <enum name="GL_PIXEL_MAP_I_TO_A_SIZE"/>
            <enum name="GL_PIXEL_MAP_R_TO_R_SIZE"/>
            <enum name="GL_PIXEL_MAP_G_TO_G_SIZE"/>
            <enum name="GL_PIXEL_MAP_B_TO_B_SIZE"/>
            <enum name="GL_PIXEL_MAP_A_TO_A_SIZE"/>
            <enum name="GL_MAP_COLOR"/>
            <enum name="GL_MAP_STENCIL"/>
            <enum name="GL_INDEX_SHIFT"/>
            <enum name="GL_INDEX_OFFSET"/>
            <enum name="GL_RED_SCALE"/>
            <enum name="GL_RED_BIAS"/>
            <enum name="GL_ZOOM_X"/>
            <enum name="GL_ZOOM_Y"/>
            <enum name="GL_GREEN_SCALE"/>
            <enum name="GL_GREEN_BIAS"/>
            <enum name="GL_BLUE_SCALE"/>
            <enum name="GL_BLUE_BIAS"/>
            <enum name="GL_ALPHA_SCALE"/>
            <enum name="GL_ALPHA_BIAS"/>
            <enum name="GL_DEPTH_SCALE"/>
            <enum name="GL_DEPTH_BIAS"/>
            <enum name="GL_MAX_EVAL_ORDER"/>
            <enum name="GL_MAX_LIGHTS"/>
            <enum name="GL_MAX_CLIP_PLANES"/>
            <enum name="GL_MAX_PIXEL_MAP_TABLE"/>
            <enum name="GL_MAX_ATTRIB_STACK_DEPTH"/>
            <enum name="GL_MAX_MODELVIEW_STACK_DEPTH"/>
            <enum name="GL_MAX_NAME_STACK_DEPTH"/>
            <enum name="GL_MAX_PROJECTION_STACK_DEPTH"/>
            <enum name="GL_MAX_TEXTURE_STACK_DEPTH"/>
            <enum name="GL_INDEX_BITS"/>
            <enum name="GL_RED_BITS"/>
            <enum name="GL_GREEN_BITS"/>
            <enum name="GL_BLUE_BITS"/>
            <enum name="GL_ALPHA_BITS"/>
            <enum name="GL_DEPTH_BITS"/>
            <enum name="GL_STENCIL_BITS"/>
            <enum name="GL_ACCUM_RED_BITS"/>
            <enum name="GL_ACCUM_GREEN_BITS"/>
            <enum name="GL_ACCUM_BLUE_BITS"/>
            <enum name="GL_ACCUM_ALPHA_BITS"/>
            <enum name="GL_NAME_STACK_DEPTH"/>
            <enum name="GL_AUTO_NORMAL"/>
            <enum name="GL_MAP1_COLOR_4"/>
            <enum name="GL_MAP1_INDEX"/>
            <enum name="GL_MAP1_NORMAL"/>
            <enum name="GL_MAP1_TEXTURE_COORD_1"/>
            <enum name="GL_MAP1_TEXTURE_COORD_2"/>
            <enum name="GL_MAP1_TEXTURE_COORD_3"/>
            <enum name="GL_MAP1_TEXTURE_COORD_4"/>
            <enum name="GL_MAP1_VERTEX_3"/>
            <enum name="GL_MAP1_VERTEX_4"/>
            <enum name="GL_MAP2_COLOR_4"/>
            <enum name="GL_MAP2_INDEX"/>
            <enum name="GL_MAP2_NORMAL"/>
            <enum name="GL_MAP2_TEXTURE_COORD_1"/>
            <enum name="GL_MAP2_TEXTURE_COORD_2"/>
            <enum name="GL_MAP2_TEXTURE_COORD_3"/>
            <enum name="GL_MAP2_TEXTURE_COORD_4"/>
            <enum name="GL_MAP2_VERTEX_3"/>
            <enum name="GL_MAP2_VERTEX_4"/>
            <enum name="GL_MAP1_GRID_DOMAIN"/>
            <enum name="GL_MAP1_GRID_SEGMENTS"/>
            <enum name="GL_MAP2_GRID_DOMAIN"/>
            <enum name="GL_MAP2_GRID_SEGMENTS"/>
            <enum name="GL_TEXTURE_COMPONENTS"/>
            <enum name="GL_TEXTURE_BORDER"/>
            <enum name="GL_AMBIENT"/>
            <enum name="GL_DIFFUSE"/>
            <enum name="GL_SPECULAR"/>
            <enum name="GL_POSITION"/>
            <enum name="GL_SPOT_DIRECTION"/>
            <enum name="GL_SPOT_EXPONENT"/>
            <enum name="GL_SPOT_CUTOFF"/>
            <enum name="GL_CONSTANT_ATTENUATION"/>
            <enum name="GL_LINEAR_ATTENUATION"/>
            <enum name="GL_QUADRATIC_ATTENUATION"/>
            <enum name="GL_COMPILE"/>
            <enum name="GL_COMPILE_AND_EXECUTE"/>
            <enum name="GL_2_BYTES"/>
            <enum name="GL_3_BYTES"/>
            <enum name="GL_4_BYTES"/>
            <enum name="GL_EMISSION"/>
            <enum name="GL_SHININESS"/>
            <enum name="GL_AMBIENT_AND_DIFFUSE"/>
            <enum name="GL_COLOR_INDEXES"/>
            <enum name="GL_MODELVIEW"/>
            <enum name="GL_PROJECTION"/>
            <enum name="GL_COLOR_INDEX"/>
            <enum name="GL_LUMINANCE"/>
            <enum name="GL_LUMINANCE_ALPHA"/>
            <enum name="GL_BITMAP"/>
            <enum name="GL_RENDER"/>
            <enum name="GL_FEEDBACK"/>
            <enum name="GL_SELECT"/>
            <enum name="GL_FLAT"/>
            <enum name="GL_SMOOTH"/>
            <enum name="GL_S"/>
            <enum name="GL_T"/>
            <enum name="GL_R"/>
            <enum name="GL_Q"/>
            <enum name="GL_MODULATE"/>
            <enum name="GL_DECAL"/>
            <enum name="GL_TEXTURE_ENV_MODE"/>
            <enum name="GL_TEXTURE_ENV_COLOR"/>
            <enum name="GL_TEXTURE_ENV"/>
            <enum name="GL_EYE_LINEAR"/>
            <enum name="GL_OBJECT_LINEAR"/>
            <enum name="GL_SPHERE_MAP"/>
            <enum name="GL_TEXTURE_GEN_MODE"/>
            <enum name="GL_OBJECT_PLANE"/>
            <enum name="GL_EYE_PLANE"/>
            <enum name="GL_CLAMP"/>
            <enum name="GL_CLIP_PLANE0"/>
            <enum name="GL_CLIP_PLANE1"/>
            <enum name="GL_CLIP_PLANE2"/>
            <enum name="GL_CLIP_PLANE3"/>
            <enum name="GL_CLIP_PLANE4"/>
            <enum name="GL_CLIP_PLANE5"/>
            <enum name="GL_LIGHT0"/>
            <enum name="GL_LIGHT1"/>
            <enum name="GL_LIGHT2"/>
            <enum name="GL_LIGHT3"/>
            <enum name="GL_LIGHT4"/>
            <enum name="GL_LIGHT5"/>
            <enum name="GL_LIGHT6"/>
            <enum name="GL_LIGHT7"/>
            <command name="glCullFace"/>
            <command name="glFrontFace"/>
            <command name="glHint"/>
            <command name="glLineWidth"/>
            <command name="glPointSize"/>
            <command name="glPolygonMode"/>
            <command name="glScissor"/>
            <command name="glTexParameterf"/>
            <command name="glTexParameterfv"/>
            <command name="glTexParameteri"/>
            <command name="glTexParameteriv"/>
            <command name="glTexImage1D"/>
            <command name="glTexImage2D"/>
            <command name="glDrawBuffer"/>
            <command name="glClear"/>
            <command name="glClearColor"/>
            <command name="glClearStencil"/>
            <command name="glClearDepth"/>
            <command name="glStencilMask"/>
            <command name="glColorMask"/>
            <command name="glDepthMask"/>
            <command name="glDisable"/>
            <command name="glEnable"/>
            <command name="glFinish"/>
            <command name="glFlush"/>
            <command name="glBlendFunc"/>
            <command name="glLogicOp"/>
            <command name="glStencilFunc"/>
            <command name="glStencilOp"/>
            <command name="glDepthFunc"/>
            <command name="glPixelStoref"/>
            <command name="glPixelStorei"/>
            <command name="glReadBuffer"/>
            <command name="glReadPixels"/>
            <command name="glGetBooleanv"/>
            <command name="glGetDoublev"/>
            <command name="glGetError"/>
            <command name="glGetFloatv"/>
            <command name="glGetIntegerv"/>
            <command name="glGetString"/>
            <command name="glGetTexImage"/>
            <command name="glGetTexParameterfv"/>
            <command name="glGetTexParameteriv"/>
            <command name="glGetTexLevelParameterfv"/>
            <command name="glGetTexLevelParameteriv"/>
            <command name="glIsEnabled"/>
            <command name="glDepthRange"/>
            <command name="glViewport"/>
            <command name="glNewList"/>
            <command name="glEndList"/>
            <command name="glCallList"/>
            <command name="glCallLists"/>
            <command name="glDeleteLists"/>
            <command name="glGenLists"/>
            <command name="glListBase"/>
            <command name="glBegin"/>
            <command name="glBitmap"/>
            <command name="glColor3b"/>
            <command name="glColor3bv"/>
            <command name="glColor3d"/>
            <command name="glColor3dv"/>
            <command name="glColor3f"/>
            <command name="glColor3fv"/>
            <command name="glColor3i"/>
            <command name="glColor3iv"/>
            <command name="glColor3s"/>
            <command name="glColor3sv"/>
            <command name="glColor3ub"/>
            <command name="glColor3ubv"/>
            <command name="glColor3ui"/>
            <command name="glColor3uiv"/>
            <command name="glColor3us"/>
            <command name="glColor3usv"/>
            <command name="glColor4b"/>
            <command name="glColor4bv"/>
            <command name="glColor4d"/>
            <command name="glColor4dv"/>
            <command name="glColor4f"/>
            <command name="glColor4fv"/>
            <command name="glColor4i"/>
            <command name="glColor4iv"/>
            <command name="glColor4s"/>
            <command name="glColor4sv"/>
            <command name="glColor4ub"/>
            <command name="glColor4ubv"/>
            <command name="glColor4ui"/>
            <command name="glColor4uiv"/>
            <command name="glColor4us"/>
            <command name="glColor4usv"/>
            <command name="glEdgeFlag"/>
            <command name="glEdgeFlagv"/>
            <command name="glEnd"/>
            <command name="glIndexd"/>
            <command name="glIndexdv"/>
            <command name="glIndexf"/>
            <command name="glIndexfv"/>
            <command name="glIndexi"/>
            <command name="glIndexiv"/>
            <command name="glIndexs"/>
            <command name="glIndexsv"/>
            <command name="glNormal3b"/>
            <command name="glNormal3bv"/>
            <command name="glNormal3d"/>
            <command name="glNormal3dv"/>
            <command name="glNormal3f"/>
            <command name="glNormal3fv"/>
            <command name="glNormal3i"/>
            <command name="glNormal3iv"/>
            <command name="glNormal3s"/>
            <command name="glNormal3sv"/>
            <command name="glRasterPos2d"/>
            <command name="glRasterPos2dv"/>
            <command name="glRasterPos2f"/>
            <command name="glRasterPos2fv"/>
            <command name="glRasterPos2i"/>
            <command name="glRasterPos2iv"/>
            <command name="glRasterPos2s"/>
            <command name="glRasterPos2sv"/>
            <command name="glRasterPos3d"/>
            <command name="glRasterPos3dv"/>
            <command name="glRasterPos3f"/>
            <command name="glRasterPos3fv"/>
            <command name="glRasterPos3i"/>
            <command name="glRasterPos3iv"/>
            <command name="glRasterPos3s"/>
            <command name="glRasterPos3sv"/>
            <command name="glRasterPos4d"/>
            <command name="glRasterPos4dv"/>
            <command name="glRasterPos4f"/>
            <command name="glRasterPos4fv"/>
            <command name="glRasterPos4i"/>
            <command name="glRasterPos4iv"/>
            <command name="glRasterPos4s"/>
            <command name="glRasterPos4sv"/>
            <command name="glRectd"/>
            <command name="glRectdv"/>
            <command name="glRectf"/>
            <command name="glRectfv"/>
            <command name="glRecti"/>
            <command name="glRectiv"/>
            <command name="glRects"/>
            <command name="glRectsv"/>
            <command name="glTexCoord1d"/>
            <command name="glTexCoord1dv"/>
            <command name="glTexCoord1f"/>
            <command name="glTexCoord1fv"/>
            <command name="glTexCoord1i"/>
            <command name="glTexCoord1iv"/>
            <command name="glTexCoord1s"/>
            <command name="glTexCoord1sv"/>
            <command name="glTexCoord2d"/>
            <command name="glTexCoord2dv"/>
            <command name="glTexCoord2f"/>
            <command name="glTexCoord2fv"/>
            <command name="glTexCoord2i"/>
            <command name="glTexCoord2iv"/>
            <command name="glTexCoord2s"/>
            <command name="glTexCoord2sv"/>
            <command name="glTexCoord3d"/>
            <command name="glTexCoord3dv"/>
            <command name="glTexCoord3f"/>
            <command name="glTexCoord3fv"/>
            <command name="glTexCoord3i"/>
            <command name="glTexCoord3iv"/>
            <command name="glTexCoord3s"/>
            <command name="glTexCoord3sv"/>
            <command name="glTexCoord4d"/>
            <command name="glTexCoord4dv"/>
            <command name="glTexCoord4f"/>
            <command name="glTexCoord4fv"/>
            <command name="glTexCoord4i"/>
            <command name="glTexCoord4iv"/>
            <command name="glTexCoord4s"/>
            <command name="glTexCoord4sv"/>
            <command name="glVertex2d"/>
            <command name="glVertex2dv"/>
            <command name="glVertex2f"/>
            <command name="glVertex2fv"/>
            <command name="glVertex2i"/>
            <command name="glVertex2iv"/>
            <command name="glVertex2s"/>
            <command name="glVertex2sv"/>
            <command name="glVertex3d"/>
            <command name="glVertex3dv"/>
            <command name="glVertex3f"/>
            <command name="glVertex3fv"/>
            <command name="glVertex3i"/>
            <command name="glVertex3iv"/>
            <command name="glVertex3s"/>
            <command name="glVertex3sv"/>
            <command name="glVertex4d"/>
            <command name="glVertex4dv"/>
            <command name="glVertex4f"/>
            <command name="glVertex4fv"/>
            <command name="glVertex4i"/>
            <command name="glVertex4iv"/>
            <command name="glVertex4s"/>
            <command name="glVertex4sv"/>
            <command name="glClipPlane"/>
            <command name="glColorMaterial"/>
            <command name="glFogf"/>
            <command name="glFogfv"/>
            <command name="glFogi"/>
            <command name="glFogiv"/>
            <command name="glLightf"/>
            <command name="glLightfv"/>
            <command name="glLighti"/>
            <command name="glLightiv"/>
            <command name="glLightModelf"/>
            <command name="glLightModelfv"/>
            <command name="glLightModeli"/>
            <command name="glLightModeliv"/>
            <command name="glLineStipple"/>
            <command name="glMaterialf"/>
            <command name="glMaterialfv"/>
            <command name="glMateriali"/>
            <command name="glMaterialiv"/>
            <command name="glPolygonStipple"/>
            <command name="glShadeModel"/>
            <command name="glTexEnvf"/>
            <command name="glTexEnvfv"/>
            <command name="glTexEnvi"/>
            <command name="glTexEnviv"/>
            <command name="glTexGend"/>
            <command name="glTexGendv"/>
            <command name="glTexGenf"/>
            <command name="glTexGenfv"/>
            <command name="glTexGeni"/>
            <command name="glTexGeniv"/>
            <command name="glFeedbackBuffer"/>
            <command name="glSelectBuffer"/>
            <command name="glRenderMode"/>
            <command name="glInitNames"/>
            <command name="glLoadName"/>
            <command name="glPassThrough"/>
            <command name="glPopName"/>
            <command name="glPushName"/>
            <command name="glClearAccum"/>
            <command name="glClearIndex"/>
            <command name="glIndexMask"/>
            <command name="glAccum"/>
            <command name="glPopAttrib"/>
            <command name="glPushAttrib"/>
            <command name="glMap1d"/>
            <command name="glMap1f"/>
            <command name="glMap2d"/>
            <command name="glMap2f"/>
            <command name="glMapGrid1d"/>
            <command name="glMapGrid1f"/>
            <command name="glMapGrid2d"/>
            <command name="glMapGrid2f"/>
            <command name="glEvalCoord1d"/>
            <command name="glEvalCoord1dv"/>
            <command name="glEvalCoord1f"/>
            <command name="glEvalCoord1fv"/>
            <command name="glEvalCoord2d"/>
            <command name="glEvalCoord2dv"/>
            <command name="glEvalCoord2f"/>
            <command name="glEvalCoord2fv"/>
            <command name="glEvalMesh1"/>
            <command name="glEvalPoint1"/>
            <command name="glEvalMesh2"/>
            <command name="glEvalPoint2"/>
            <command name="glAlphaFunc"/>
            <command name="glPixelZoom"/>
            <command name="glPixelTransferf"/>
            <command name="glPixelTransferi"/>
            <command name="glPixelMapfv"/>
            <command name="glPixelMapuiv"/>
            <command name="glPixelMapusv"/>
            <command name="glCopyPixels"/>
            <command name="glDrawPixels"/>
            <command name="glGetClipPlane"/>
            <command name="glGetLightfv"/>
            <command name="glGetLightiv"/>
            <command name="glGetMapdv"/>
            <command name="glGetMapfv"/>
            <command name="glGetMapiv"/>
            <command name="glGetMaterialfv"/>
            <command name="glGetMaterialiv"/>
            <command name="glGetPixelMapfv"/>
            <command name="glGetPixelMapuiv"/>
            <command name="glGetPixelMapusv"/>
            <command name="glGetPolygonStipple"/>
            <command name="glGetTexEnvfv"/>
            <command name="glGetTexEnviv"/>
            <command name="glGetTexGendv"/>
            <command name="glGetTexGenfv"/>
            <command name="glGetTexGeniv"/>
            <command name="glIsList"/>
            <command name="glFrustum"/>
            <command name="glLoadIdentity"/>
            <command name="glLoadMatrixf"/>
            <command name="glLoadMatrixd"/>
            <command name="glMatrixMode"/>
            <command name="glMultMatrixf"/>
            <command name="glMultMatrixd"/>
            <command name="glOrtho"/>
            <command name="glPopMatrix"/>
            <command name="glPushMatrix"/>
            <command name="glRotated"/>
            <command name="glRotatef"/>
            <command name="glScaled"/>
            <command name="glScalef"/>
            <command name="glTranslated"/>
            <command name="glTranslatef"/>
        </require>
    </feature>
</registry>
