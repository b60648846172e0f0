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
  <artifactId>maps</artifactId>
  <name>NetConsole maps (georeferenced images, exports, map matching)</name>

  <dependencies>
    <dependency>
      <groupId>org.netconsole</groupId>
      <artifactId>dr-core</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <!-- test scope only: the bundled-map generator and the accuracy runs read the simulator's site
         geometry and scenarios; the maps library itself does not depend on the simulator -->
    <dependency>
      <groupId>org.netconsole</groupId>
      <artifactId>simulator</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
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
  </dependencies>

  <profiles>
    <profile>
      <!-- mvn -B -q -pl maps -am test -DskipTests -Dmeasure=<Class>: runs a measurement command -->
      <id>measure</id>
      <activation>
        <property>
          <name>measure</name>
          <value>MatchingAccuracyReport</value>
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
                  <commandlineArgs>org.netconsole.maps.accuracy.MatchingAccuracyReport ${measure.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
