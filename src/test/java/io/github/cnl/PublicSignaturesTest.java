package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.domain.JavaCodeUnit;
import com.tngtech.archunit.core.domain.JavaField;
import com.tngtech.archunit.core.domain.JavaMember;
import com.tngtech.archunit.core.domain.JavaModifier;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;

/**
 * No public or protected member of a public type of cnl names a type of cnl that a user cannot
 * reach: a package-private type in a public signature would be API a user can call but not name.
 */
class PublicSignaturesTest {

    private static final JavaClasses CLASSES = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("io.github.cnl");

    @Test
    void publicMembersOfPublicTypes_nameOnlyPublicTypesOfCnl() {
        Set<String> leaks = new TreeSet<>();
        for (JavaClass c : CLASSES) {
            if (!reachable(c)) {
                continue;
            }
            for (JavaMember m : c.getMembers()) {
                Set<JavaModifier> mods = m.getModifiers();
                if (!mods.contains(JavaModifier.PUBLIC) && !(mods.contains(JavaModifier.PROTECTED)
                        && !c.getModifiers().contains(JavaModifier.FINAL))) {
                    continue;
                }
                if (m.getModifiers().contains(JavaModifier.SYNTHETIC)) {
                    continue;
                }
                for (JavaClass t : named(m)) {
                    if (t.getPackageName().startsWith("io.github.cnl") && !reachable(t)) {
                        leaks.add(m.getFullName() + " names " + t.getName());
                    }
                }
            }
        }
        assertEquals("", String.join("\n", leaks));
    }

    /** The raw types a member's signature names: its type, return type, parameters, exceptions. */
    private static List<JavaClass> named(JavaMember m) {
        List<JavaClass> types = new ArrayList<>();
        if (m instanceof JavaField f) {
            types.add(f.getRawType());
            types.addAll(f.getType().getAllInvolvedRawTypes());
        } else if (m instanceof JavaCodeUnit u) {
            types.add(u.getRawReturnType());
            types.addAll(u.getReturnType().getAllInvolvedRawTypes());
            types.addAll(u.getRawParameterTypes());
            u.getParameterTypes().forEach(p -> types.addAll(p.getAllInvolvedRawTypes()));
            types.addAll(u.getExceptionTypes());
        }
        return types;
    }

    /** Public, and so are all its enclosing classes. */
    private static boolean reachable(JavaClass c) {
        for (JavaClass k = c; k != null; k = k.getEnclosingClass().orElse(null)) {
            if (!k.getModifiers().contains(JavaModifier.PUBLIC)) {
                return false;
            }
        }
        return true;
    }
}
