"""Acceptance 3 of issue 3, the FMI behaviour through fmpy's FMU2Slave: FMU state get/set and
serialize/deserialize reproduce the run bit for bit, reset + rerun reproduces, bad parameters
raise with the FMU's message naming the parameter, wrong call order is an error, not a crash.
The independent reference is the same run without the state operations."""

import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

SMALL = {"spans": "25.8 25.8", "approach_length": 20.0, "speed": 120.0, "roughness": 3, "seed": 7}


@pytest.fixture(scope="module")
def unpacked(train_track_bridge_fmu):
    directory = extract(str(train_track_bridge_fmu))
    yield directory, read_model_description(directory)
    shutil.rmtree(directory, ignore_errors=True)


def slave(unpacked, name="instance"):
    directory, md = unpacked
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=directory,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate()
    return fmu


def vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def set_values(fmu, md, values):
    by_name = {v.name: v for v in md.modelVariables}
    for name, value in values.items():
        v = by_name[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [value])
        elif v.type in ("Integer", "Enumeration"):
            fmu.setInteger([v.valueReference], [value])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [value])
        else:
            fmu.setString([v.valueReference], [value])


def initialize(fmu, md, values=SMALL):
    fmu.setupExperiment(startTime=0.0)
    set_values(fmu, md, values)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def run(fmu, md, t0, h, n):
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    rows = []
    for k in range(n):
        fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        rows.append(fmu.getReal(outputs))
    return np.array(rows)


def same_bits(a, b):
    return np.array_equal(np.asarray(a).view(np.uint64), np.asarray(b).view(np.uint64))


def test_fmu_state_get_set_and_bytes_reproduce_bit_for_bit(unpacked):
    _, md = unpacked
    fmu = slave(unpacked)
    initialize(fmu, md)
    run(fmu, md, 0.0, 0.01, 30)
    state = fmu.getFMUstate()
    first = run(fmu, md, 0.3, 0.01, 40)
    assert np.max(np.abs(first)) > 0.0

    fmu.setFMUstate(state)
    assert same_bits(run(fmu, md, 0.3, 0.01, 40), first)

    data = fmu.serializeFMUstate(state)
    copy = fmu.deSerializeFMUstate(data)
    fmu.setFMUstate(copy)
    assert same_bits(run(fmu, md, 0.3, 0.01, 40), first)

    # Into a second instance, initialized with other parameters.
    other = slave(unpacked, "other")
    initialize(other, md, {"spans": "25.8", "approach_length": 5.0})
    moved = other.deSerializeFMUstate(data)
    other.setFMUstate(moved)
    assert same_bits(run(other, md, 0.3, 0.01, 40), first)
    for instance, states in ((fmu, (state, copy)), (other, (moved,))):
        for s in states:
            instance.freeFMUstate(s)
        instance.terminate()
        instance.freeInstance()


def test_reset_and_rerun_reproduces(unpacked):
    _, md = unpacked
    fmu = slave(unpacked)
    initialize(fmu, md)
    first = run(fmu, md, 0.0, 0.02, 30)
    fmu.reset()
    initialize(fmu, md)
    assert same_bits(run(fmu, md, 0.0, 0.02, 30), first)
    fmu.terminate()
    fmu.freeInstance()


def test_a_bad_parameter_raises_with_the_fmu_message_naming_it(unpacked, capsys):
    _, md = unpacked
    fmu = slave(unpacked)
    fmu.setupExperiment(startTime=0.0)
    set_values(fmu, md, {"l_be": 5.0})  # in range, but not a multiple of l_re = 0.645
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException) as raised:
        fmu.exitInitializationMode()
    assert "fmi2ExitInitializationMode" in str(raised.value)
    log = capsys.readouterr().out
    assert "l_be = 5" in log and "integer multiple of l_re" in log, log

    fmu.reset()
    with pytest.raises(FMICallException):
        set_values(fmu, md, {"m_c": -1.0})
    assert "m_c = -1" in capsys.readouterr().out
    with pytest.raises(FMICallException):
        set_values(fmu, md, {"spans": "129 x"})
    assert "spans" in capsys.readouterr().out
    fmu.freeInstance()


def test_wrong_call_order_is_an_error_not_a_crash(unpacked, capsys):
    _, md = unpacked
    fmu = slave(unpacked)
    with pytest.raises(FMICallException) as raised:
        fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert raised.value.status == 3  # fmi2Error
    assert "illegal call" in capsys.readouterr().out
    with pytest.raises(FMICallException):
        fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        fmu.getReal([vrs(md)["front_x"]])
    # Nothing broke: the proper sequence still works.
    initialize(fmu, md)
    run(fmu, md, 0.0, 0.01, 3)
    with pytest.raises(FMICallException):
        set_values(fmu, md, {"speed": 50.0})  # fixed parameter after initialization
    with pytest.raises(FMICallException):
        fmu.doStep(currentCommunicationPoint=5.0, communicationStepSize=0.01)  # wrong time
    fmu.terminate()
    fmu.freeInstance()
