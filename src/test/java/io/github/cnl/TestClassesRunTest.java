package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.lang.annotation.Annotation;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import net.jqwik.api.Group;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import org.junit.platform.commons.annotation.Testable;

/**
 * Every test written under {@code src/test/java} runs: a class that holds test methods has a name
 * that surefire's default includes match ({@code Test*}, {@code *Test}, {@code *Tests},
 * {@code *TestCase}; the pom sets no other), a JUnit test in an inner class sits in a
 * {@code @Nested} one, and a jqwik property never sits in a JUnit {@code @Nested} class, where no
 * engine finds it (jqwik's own nesting is {@code @Group}). The compiled test classes are scanned; a
 * test annotation is any annotation meta-annotated with the platform's {@code @Testable}.
 */
class TestClassesRunTest {

    private static final List<String> PREFIXES = List.of("Test");
    private static final Set<String> EXAMPLES = Set.of(TestClassesRunTest.class.getName(),
            PropertyExamples.class.getName());
    private static final List<String> SUFFIXES = List.of("Test", "Tests", "TestCase");

    /** @return whether surefire's default includes match a top-level class of this simple name */
    static boolean surefireRuns(String simpleName) {
        return PREFIXES.stream().anyMatch(simpleName::startsWith) || SUFFIXES.stream().anyMatch(simpleName::endsWith);
    }

    /** @return the problems of a top-level class and of its member classes, none if every test of it runs */
    static List<String> problems(Class<?> top) {
        List<String> problems = new ArrayList<>();
        if (!Modifier.isAbstract(top.getModifiers()) && holdsTests(top) && !surefireRuns(top.getSimpleName())) {
            problems.add(top.getName() + " holds tests, but surefire runs only classes named Test*, *Test, *Tests "
                    + "or *TestCase");
        }
        problems.addAll(nestingProblems(top));
        return problems;
    }

    /** @return the problems of the member classes of a class, at any depth */
    static List<String> nestingProblems(Class<?> outer) {
        List<String> problems = new ArrayList<>();
        nestingProblems(outer, problems);
        return problems;
    }

    private static void nestingProblems(Class<?> outer, List<String> problems) {
        for (Class<?> member : outer.getDeclaredClasses()) {
            boolean inner = !Modifier.isStatic(member.getModifiers());
            if (declares(member, "org.junit.") && !(inner && member.isAnnotationPresent(Nested.class))) {
                problems.add(member.getName() + " holds JUnit tests but is not a non-static @Nested class: "
                        + "they never run");
            }
            if (declares(member, "net.jqwik.") && !(inner && member.isAnnotationPresent(Group.class))) {
                problems.add(member.getName() + " holds jqwik properties in a nested class that is not a jqwik "
                        + "@Group (a JUnit @Nested class hides them): they never run");
            }
            nestingProblems(member, problems);
        }
    }

    /** Whether the class, a superclass or a member class declares a test method. */
    private static boolean holdsTests(Class<?> c) {
        for (Class<?> k = c; k != null && k != Object.class; k = k.getSuperclass()) {
            if (declares(k, "")) {
                return true;
            }
        }
        return Stream.of(c.getDeclaredClasses()).anyMatch(TestClassesRunTest::holdsTests);
    }

    /** Whether the class itself declares a method with a test annotation from a package starting so. */
    private static boolean declares(Class<?> c, String annotationPackage) {
        for (Method m : c.getDeclaredMethods()) {
            for (Annotation a : m.getAnnotations()) {
                if (a.annotationType().getName().startsWith(annotationPackage)
                        && testable(a.annotationType(), new HashSet<>())) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean testable(Class<? extends Annotation> type, Set<Class<?>> seen) {
        if (type == Testable.class) {
            return true;
        }
        if (!seen.add(type)) {
            return false;
        }
        for (Annotation meta : type.getAnnotations()) {
            if (testable(meta.annotationType(), seen)) {
                return true;
            }
        }
        return false;
    }

    /**
     * The top-level classes compiled from a source still in src/test/java (a renamed class may
     * leave its old class file behind), but this one and {@link PropertyExamples}, whose examples
     * break the rules.
     */
    private static List<Class<?>> compiledTestClasses() throws IOException, URISyntaxException, ClassNotFoundException {
        Path root = Path.of(TestClassesRunTest.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        List<Class<?>> classes = new ArrayList<>();
        try (Stream<Path> files = Files.walk(root)) {
            for (Path file : files.filter(f -> f.toString().endsWith(".class")).sorted().toList()) {
                String name = root.relativize(file).toString().replace(file.getFileSystem().getSeparator(), ".")
                        .replaceFirst("\\.class$", "");
                boolean hasSource = Files.exists(Path.of("src", "test", "java", name.replace('.', '/') + ".java"));
                if (!name.contains("$") && !EXAMPLES.contains(name) && hasSource) {
                    classes.add(Class.forName(name, false, TestClassesRunTest.class.getClassLoader()));
                }
            }
        }
        return classes;
    }

    @Test
    void everyTestUnderSrcTestJava_isFoundBySurefireAndItsEngine() throws Exception {
        List<Class<?>> classes = compiledTestClasses();
        assertTrue(classes.stream().anyMatch(c -> c.getSimpleName().equals("PlanarArmTest")),
                "the scan must see the compiled test classes, saw " + classes.size());
        List<String> problems = new ArrayList<>();
        for (Class<?> c : classes) {
            problems.addAll(problems(c));
        }
        assertEquals(List.of(), problems);
    }

    @Test
    void surefireNames_areTheDefaultIncludes() {
        for (String runs : List.of("PlanarArmTest", "TestPlanarArm", "ArmTests", "ArmTestCase")) {
            assertTrue(surefireRuns(runs), runs);
        }
        for (String skipped : List.of("LearnerFileRoundTripProperties", "ArmCheck", "ArmTester", "ArmTesting")) {
            assertFalse(surefireRuns(skipped), skipped);
        }
    }

    @Test
    void theScan_catchesEachWayATestIsLost() {
        assertEquals(1, nestingProblems(PropertyExamples.OutsideAGroup.class).size());
        assertEquals(1, nestingProblems(TestInPlainInnerClass.class).size());
        assertEquals(1, nestingProblems(TestInStaticNestedClass.class).size());
        assertEquals(List.of(), nestingProblems(WellNested.class));
        assertEquals(List.of(), nestingProblems(PropertyExamples.Grouped.class));
        assertEquals(1, problems(WellNested.class).size(), "a name surefire skips: " + problems(WellNested.class));
        assertTrue(holdsTests(WellNested.class) && holdsTests(PropertyExamples.OutsideAGroup.class),
                "both JUnit's @Test and jqwik's @Property count as tests");
    }

    /** Examples for the scan, never run themselves (surefire skips member classes). */
    static class TestInPlainInnerClass {
        class Inner {
            @Test
            void neverRun() {
            }
        }
    }

    static class TestInStaticNestedClass {
        static class Inner {
            @Test
            void neverRun() {
            }
        }
    }

    static class WellNested {
        @Test
        void runs() {
        }

        @Nested
        class Inner {
            @Test
            void runsToo() {
            }
        }
    }
}
