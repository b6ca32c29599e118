<?xml version="1.0" encoding="UTF-8"?>
<registry>
<types>
    <type>typedef unsigned int <name>GLenum</name>;</type>
    <type>typedef int <name>GLint</name>;</type>
</types>
<commands namespace="GL">
    <command>
        <proto>void <name>glFoo</name></proto>
        <param><ptype>GLenum</ptype> <name>mode</name></param>
    </command>
</commands>

<feature api="0" name="GL_VERSION_1_0" number="1.0">
    <require><type name="GLenum"/></require>
</feature>
<feature api="gl" name="GL_VERSION_1_2" number="1.2">
    <require><command name="glFoo"/></require>
</feature>
<extensions>
    <extension name="GL_FOO_bar" supported="gl|glcore">
        <require><command name="glFoo"/></require>
    </extension>
    <extension name="GL_OES_only" supported="gles2">
        <require><command name="glFoo"/></require>
    </extension>
</extensions>
</registry>
