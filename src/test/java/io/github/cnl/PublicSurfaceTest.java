package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.domain.JavaModifier;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;

/**
 * The public types of the kernel, the learner, its models and its files, named one by one: a type
 * becomes public only by a decision recorded here (README, "Stable API", says which of them a user
 * calls). The agents, the learner's environment and the multi-output model are package-private.
 */
class PublicSurfaceTest {

    private static final List<String> PACKAGES = List.of("io.github.cnl.amas", "io.github.cnl.core",
            "io.github.cnl.core.model", "io.github.cnl.persist");

    /** The stable API of these packages (README, "Stable API"). */
    private static final Set<String> STABLE = Set.of(
            "core.ContextLearner", "core.LearnerConfig", "core.LearnerConfig$Builder", "core.PerceptionRanges",
            "core.PredictionError", "core.Exploitation", "core.LearnerSnapshot", "core.ContextSnapshot",
            "core.LearnerStatistics", "core.LearnerListener", "core.SeededRandom",
            "persist.LearnerFile", "persist.LearnerFile$Contents", "persist.LearnerFile$Table",
            "persist.InvalidLearnerFileException", "persist.InvalidLearnerFileException$Reason");

    /** Public because another package of cnl uses them; marked "not part of the stable API". */
    private static final Set<String> INTERNAL = Set.of(
            "amas.Agent", "amas.Amas", "amas.Environment", "amas.ExecutionPolicy", "amas.AgentFailureException",
            "core.ContextState", "core.LearnerState",
            "core.model.LocalModel", "core.model.MillerLocalModel", "core.model.AffineModelUpdate",
            "core.model.UpdateWeighting", "core.model.WeightedMillerRegression",
            "persist.AtomicFile", "persist.AtomicFile$Content", "persist.LegacyArmSidecar");

    @Test
    void publicTypes_areExactlyTheStableAndTheMarkedInternalOnes() {
        JavaClasses classes = new ClassFileImporter().withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages(PACKAGES);
        Set<String> actual = new TreeSet<>();
        for (JavaClass c : classes) {
            if (PACKAGES.contains(c.getPackageName()) && isPublic(c)) {
                actual.add(c.getName().substring("io.github.cnl.".length()));
            }
        }
        Set<String> expected = new TreeSet<>(STABLE);
        expected.addAll(INTERNAL);
        assertEquals(expected, actual);
    }

    /** Public, and so are all its enclosing classes. */
    private static boolean isPublic(JavaClass c) {
        for (JavaClass k = c; k != null; k = k.getEnclosingClass().orElse(null)) {
            if (!k.getModifiers().contains(JavaModifier.PUBLIC)) {
                return false;
            }
        }
        return true;
    }
}
