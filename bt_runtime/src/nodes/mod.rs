//! The built-in catalogue: BT.CPP 4's controls, decorators and actions with their IDs and ports,
//! plus Nav2's generic control nodes and decorators.

pub mod actions;
pub mod controls;
pub mod decorators;

use crate::Factory;

/// Registers every built-in node (marked `builtin` in its model).
pub fn register_builtins(f: &mut Factory) {
    use actions::*;
    use controls::*;
    use decorators::*;
    let regs: &[fn(&mut Factory)] = &[
        sequence::register,
        sequence_with_memory::register,
        reactive_sequence::register,
        fallback::register,
        reactive_fallback::register,
        parallel::register,
        parallel_all::register,
        if_then_else::register,
        while_do_else::register,
        switch::register,
        try_catch::register,
        pipeline_sequence::register,
        recovery_node::register,
        round_robin::register,
        inverter::register,
        force_success::register,
        force_failure::register,
        keep_running_until_failure::register,
        repeat::register,
        retry_until_successful::register,
        timeout::register,
        delay::register,
        run_once::register,
        precondition::register,
        loop_queue::register,
        skip_unless_updated::register,
        wait_value_update::register,
        rate_controller::register,
        single_trigger::register,
        always_success::register,
        always_failure::register,
        script::register,
        script_condition::register,
        set_blackboard::register,
        unset_blackboard::register,
        sleep::register,
        was_entry_updated::register,
    ];
    for r in regs {
        r(f);
    }
    for reg in f.regs.values_mut() {
        reg.model.builtin = true;
    }
}
