package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.experiment.Cell;
import java.util.List;
import org.junit.jupiter.api.Test;

class AnswerMethodsTest {

    /** A method of the test's own that answers every goal by the first training posture. */
    private record First(String name) implements AnswerMethod {
        @Override
        public AnsweredGoals evaluate(Cell cell, AnswerData data) {
            double[] errors = new double[data.goalCount()];
            for (int g = 0; g < errors.length; g++) {
                errors[g] = data.error(g, data.posture(0));
            }
            return new AnsweredGoals(errors, 0, 0);
        }
    }

    @Test
    void theBuiltInRegistry_isTheMethodAxisOfTheComparison() {
        assertSame(ArmAxes.METHOD, AnswerMethods.builtIn().axis());
        assertSame(ArmStudies.comparisonSchema(), ArmStudies.comparisonSchema(AnswerMethods.builtIn()));
        assertEquals(List.of("nearest-neighbour", "damped-least-squares", "learner-kN0", "learner-kN-best", "jacobian",
                "closed-loop"), AnswerMethods.builtIn().methods().stream().map(AnswerMethod::name).toList());
        assertSame(AnswerMethods.LEARNER_BEST_NEIGHBORHOOD, AnswerMethods.builtIn().named("learner"));
    }

    @Test
    void aRegistryWithAMethodOfItsOwn_readsItsName_andItsSchemasAreEqual() {
        AnswerMethods methods = AnswerMethods.builtIn().toBuilder().register(new First("first")).build();
        assertEquals("first", methods.axis().parse("first").name());
        assertEquals(ArmStudies.comparisonSchema(methods), ArmStudies.comparisonSchema(methods));
        assertNotEquals(ArmStudies.comparisonSchema(), ArmStudies.comparisonSchema(methods));
        assertEquals(AnswerMethods.builtIn().names().replace(" (", ", first ("), methods.names());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> AnswerMethods.builtIn().axis().parse("first"));
        assertEquals("method must be one of " + AnswerMethods.builtIn().names() + ", got 'first'", e.getMessage());
    }

    @Test
    void aMalformedOrTakenName_isRefused_leavingTheBuilderAsItWas() {
        AnswerMethods.Builder b = AnswerMethods.builtIn().toBuilder();
        assertEquals("a method's name must be letters, digits, '-' and '_', got 'a,b'",
                assertThrows(IllegalArgumentException.class, () -> b.register(new First("a,b"))).getMessage());
        assertEquals("method name 'learner' is registered already",
                assertThrows(IllegalArgumentException.class, () -> b.register(new First("learner"))).getMessage());
        assertEquals(AnswerMethods.builtIn().methods(), b.build().methods());
    }

    @Test
    void theData_scoresAPostureOfTheArmsJoints_only() {
        Cell cell = ArmStudies.comparisonGrid().value(ArmAxes.JOINTS, 3).value(ArmAxes.TRAIN, 20)
                .value(ArmAxes.EXPLOIT, 5).value(ArmAxes.METHOD, AnswerMethods.NEAREST_NEIGHBOUR).build().cells().get(0);
        AnswerData data = AnswerData.of(cell, 4);
        assertEquals(20, data.size());
        assertEquals(5, data.goalCount());
        assertEquals(2, data.goal(0).length);
        assertEquals("posture must have 3 angles, got 2", assertThrows(IllegalArgumentException.class,
                () -> data.error(0, new double[2])).getMessage());
        double[] first = new First("first").evaluate(cell, data).errors();
        assertEquals(ComparisonEpisode.of(cell, 4).evaluate(new io.github.cnl.tasks.arm.InverseModel() {
            @Override
            public String name() {
                return "first";
            }

            @Override
            public void train(io.github.cnl.tasks.arm.TrainingSet training) {
            }

            @Override
            public double[] solve(io.github.cnl.tasks.arm.Point2 goal) {
                return data.posture(0);
            }
        }).get(ComparisonEpisode.MEAN_ERROR), java.util.Arrays.stream(first).average().orElseThrow(), 1e-15);
    }
}
