package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class ComparisonMethodTest {

    private final PlanarArm arm = PlanarArm.equalSegments(3, 50);

    @Test
    void standardMethods_makeFreshModelsOfTheirKind() {
        assertInstanceOf(NearestNeighborInverseModel.class, ComparisonMethod.nearestNeighbor().create(arm, 1));
        assertInstanceOf(DampedLeastSquaresInverseModel.class, ComparisonMethod.dampedLeastSquares().create(arm, 1));
        assertEquals("nearest-neighbour", ComparisonMethod.nearestNeighbor().name());
        assertEquals("damped-least-squares", ComparisonMethod.dampedLeastSquares().name());
    }

    @Test
    void learner_takesTheArmsNeighbourhoodAndTheExperiencesLearnerSeed() {
        LearnerInverseModel.Parameters q = new LearnerInverseModel.Parameters(0.01, 0, 1, 0.1, 99);
        ComparisonMethod m = ComparisonMethod.learner("learner", q, n -> n * 2.0);
        LearnerInverseModel model = (LearnerInverseModel) m.create(arm, 17);
        assertEquals("learner", model.name());
        assertEquals(6.0, model.config().neighborhoodMultiplier());
        assertEquals(0.01, model.config().precisionRange());
        assertEquals(LearnerInverseModel.learnerSeed(17), model.config().seed());
    }

    @Test
    void name_mustBeACsvField() {
        assertThrows(IllegalArgumentException.class, () -> new ComparisonMethod("", (a, s) -> null));
        assertThrows(IllegalArgumentException.class, () -> new ComparisonMethod("a,b", (a, s) -> null));
        assertThrows(IllegalArgumentException.class, () -> new ComparisonMethod("a\"b", (a, s) -> null));
        assertThrows(NullPointerException.class, () -> new ComparisonMethod("ok", (a, s) -> null).create(arm, 0));
    }
}
