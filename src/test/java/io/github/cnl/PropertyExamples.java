package io.github.cnl;

import net.jqwik.api.Group;
import net.jqwik.api.Property;

/**
 * Examples of jqwik properties for {@link TestClassesRunTest}'s scan, never run themselves (surefire
 * skips member classes, and this class's name is not one it runs). A property in a nested class
 * that is not a jqwik {@code @Group} is never tried, whether the class is plain or a JUnit
 * {@code @Nested} one: the scan asks for {@code @Group} only, so the plain example covers both.
 */
final class PropertyExamples {

    private PropertyExamples() {
    }

    /** A property no engine finds. */
    static class OutsideAGroup {
        class Inner {
            @Property
            boolean neverTried() {
                return false;
            }
        }
    }

    /** A property jqwik finds, in its own nesting. */
    static class Grouped {
        @Group
        class Properties {
            @Property
            boolean tried() {
                return true;
            }
        }
    }
}
