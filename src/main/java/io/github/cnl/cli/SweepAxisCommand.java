package io.github.cnl.cli;

import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.Schema;
import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmStudies;
import java.util.Set;

/**
 * A command whose options are the sweep's axes ({@code run}, {@code sweep}): the sweep's schema and
 * defaults of its registry's exploitations, the grid completed with a robot's own values
 * ({@link ArmStudies#withRobotValues}).
 */
interface SweepAxisCommand extends AxisOptions.Command {

    /** {@return the registry whose exploitations {@code --exploitation} reads} */
    AnswerMethods methods();

    @Override
    default Schema schema() {
        return ArmStudies.sweepSchema(methods());
    }

    @Override
    default Grid.Builder defaults() {
        return ArmStudies.sweepGrid(methods());
    }

    @Override
    default Grid.Builder completed(Grid.Builder grid, Set<String> given) {
        return ArmStudies.withRobotValues(grid, given);
    }
}
