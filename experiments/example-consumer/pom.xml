<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- A project that uses cnl as a library: only cnl's required dependencies come along. -->
  <groupId>io.github.cnl.example</groupId>
  <artifactId>example-consumer</artifactId>
  <version>0.1.0-SNAPSHOT</version>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- what mvn exec:java runs; -Dexec.mainClass=... runs another class -->
    <exec.mainClass>io.github.cnl.example.QuickStart</exec.mainClass>
  </properties>

  <dependencies>
    <dependency>
      <!-- not on Maven Central: run "mvn install -DskipTests" in a clone of cnl first -->
      <groupId>io.github.cnl</groupId>
      <artifactId>cnl</artifactId>
      <version>0.1.0-SNAPSHOT</version>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <!-- pinned: older Maven versions default to a compiler plugin that ignores maven.compiler.release -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
      </plugin>
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.5.0</version>
      </plugin>
    </plugins>
  </build>
</project>
