package io.github.cnl.studies;


/**
 * Runs one learning experience of the arm study, the experience of {@link ArmStudies#sweep}; called
 * from several threads at once, so it must keep no shared state.
 */
@FunctionalInterface
public interface ExperienceRunner {

    /**
     * Runs one experience.
     *
     * @param parameters its parameters, seed included
     * @return its result
     */
    ExperienceResult run(ExperienceParameters parameters);

    /** {@return the arm study's experience, {@link LearningExperience#run(ExperienceParameters)}} */
    static ExperienceRunner learning() {
        return LearningExperience::run;
    }
}
