<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.netconsole</groupId>
    <artifactId>netconsole-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>e2e</artifactId>
  <name>NetConsole end-to-end tests (sources in the top-level src/test)</name>

  <properties>
    <!-- the measure profile's package: the independent generator's measurements, or org.netconsole.e2e.ours -->
    <measure.package>org.netconsole.e2e.independent</measure.package>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.netconsole</groupId>
      <artifactId>dr-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.netconsole</groupId>
      <artifactId>simulator</artifactId>
    </dependency>
    <dependency>
      <groupId>org.netconsole</groupId>
      <artifactId>maps</artifactId>
    </dependency>
    <dependency>
      <groupId>org.netconsole</groupId>
      <artifactId>netconsole</artifactId>
    </dependency>
    <dependency>
      <groupId>org.netconsole</groupId>
      <artifactId>listener</artifactId>
    </dependency>
    <dependency>
      <!-- the 24-hour SyntheticSession of docs/PERFORMANCE.md (LargeCaptureMemoryTest) -->
      <groupId>org.netconsole</groupId>
      <artifactId>bench</artifactId>
      <version>${project.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- child JVMs -->
      <groupId>org.netconsole</groupId>
      <artifactId>link</artifactId>
      <version>${project.version}</version>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-swing-junit</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- module and package rules (ArchitectureTest): every module's classes are on this classpath -->
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- Measurements: runs the measurement commands -->
      <groupId>org.netconsole</groupId>
      <artifactId>dr-core</artifactId>
      <version>${project.version}</version>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- link's test jar checks summary.json against docs/summary.schema.json -->
      <groupId>com.networknt</groupId>
      <artifactId>json-schema-validator</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>
  <build>
    <!-- Cross-module tests live at the top level of the repository. -->
    <testSourceDirectory>${project.basedir}/../src/test/java</testSourceDirectory>
    <testResources>
      <testResource>
        <directory>${project.basedir}/../src/test/resources</directory>
      </testResource>
    </testResources>
  </build>
  <profiles>
    <profile>
      <!-- the coverage of every module's classes by all tests (each module's and these) -->
      <id>coverage</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.jacoco</groupId>
            <artifactId>jacoco-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>aggregate</id>
                <phase>verify</phase>
                <goals>
                  <goal>report-aggregate</goal>
                </goals>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <profile>
      <!-- mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=<Class>: runs a measurement command (of
           e2e.independent; -Dmeasure.package=org.netconsole.e2e.ours for those on our simulator) -->
      <id>measure</id>
      <activation>
        <property>
          <name>measure</name>
        </property>
      </activation>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>measure</id>
                <phase>test</phase>
                <goals>
                  <goal>java</goal>
                </goals>
                <configuration>
                  <mainClass>org.netconsole.core.testing.Measurements</mainClass>
                  <commandlineArgs>${measure.package}.${measure} ${measure.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
